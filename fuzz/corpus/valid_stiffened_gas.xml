<ParameterList name="pbxshock">
  <ParameterList name="Material"><Parameter name="eos" type="string" value="stiffened_gas"/><Parameter name="gamma" type="double" value="4.4"/><Parameter name="p_inf" type="double" value="6e8"/></ParameterList>
  <ParameterList name="Numerics"/>
</ParameterList>
