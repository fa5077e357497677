<Parameter name="pbxshock" type="int" value="1"/>
