<ParameterList name="pbxshock"><ParameterList><Parameter name="x"/></ParameterList><Parameter name="y" type="bool" value="maybe"/></ParameterList>
