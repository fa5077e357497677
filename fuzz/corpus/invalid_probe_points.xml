<ParameterList name="pbxshock"><ParameterList name="Probes"><ParameterList name="p"><Parameter name="points" type="int" value="0"/></ParameterList></ParameterList></ParameterList>
