<ParameterList name="pbxshock">
  <ParameterList name="Time"><Parameter name="cfl" type="double" value="2"/></ParameterList>
</ParameterList>
