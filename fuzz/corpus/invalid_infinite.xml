<ParameterList name="pbxshock"><ParameterList name="Mesh"><Parameter name="x_max" type="double" value="inf"/></ParameterList></ParameterList>
