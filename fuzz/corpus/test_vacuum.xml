<!-- Two gases flying apart at 40 times their sound speed: the gap between them drops below any
     state the EOS admits, and the run must stop with exit code 3 and say where. -->
<ParameterList name="pbxshock">
  <ParameterList name="Time"><Parameter name="end_time" type="double" value="0.2"/></ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="64"/>
    <Parameter name="cells_y" type="int" value="32"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <Parameter name="type" type="string" value="shock_tube"/>
    <ParameterList name="Shock Tube">
      <Parameter name="position" type="double" value="0.3"/>
      <Parameter name="low_velocity" type="double" value="-50"/>
      <Parameter name="high_velocity" type="double" value="50"/>
      <Parameter name="high_density" type="double" value="1"/>
      <Parameter name="high_pressure" type="double" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="directory" type="string" value="out"/></ParameterList>
</ParameterList>
