<ParameterList name="pbxshock"><ParameterList name="Time">
