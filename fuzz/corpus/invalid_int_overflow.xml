<ParameterList name="pbxshock"><ParameterList name="Mesh"><Parameter name="cells_x" type="int" value="4294967360"/></ParameterList></ParameterList>
