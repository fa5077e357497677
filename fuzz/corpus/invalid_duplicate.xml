<ParameterList name="pbxshock"><ParameterList name="Time"><Parameter name="cfl" type="double" value="0.4"/><Parameter name="cfl" type="double" value="0.4"/></ParameterList></ParameterList>
