<ParameterList name="pbxshock"><ParameterList name="Mesh"><Parameter name="cels_x" type="int" value="32"/></ParameterList></ParameterList>
