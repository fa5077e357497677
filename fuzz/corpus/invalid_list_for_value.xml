<ParameterList name="pbxshock"><ParameterList name="Time"><ParameterList name="cfl"/></ParameterList><Parameter name="Mesh" type="double" value="nan"/></ParameterList>
