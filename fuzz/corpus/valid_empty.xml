<ParameterList name="pbxshock"/>
