<ParameterList name="pbxshock"><ParameterList name="Time"><Parameter name="end_time" type="double" value="-1e308"/><Parameter name="cfl" type="double" value="inf"/></ParameterList></ParameterList>
