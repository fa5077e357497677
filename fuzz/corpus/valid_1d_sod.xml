<ParameterList name="pbxshock">
  <ParameterList name="Time"><Parameter name="end_time" type="double" value="0.2"/><Parameter name="max_steps" type="int" value="100"/></ParameterList>
  <ParameterList name="Mesh"><Parameter name="dimensions" type="int" value="1"/><Parameter name="cells_x" type="int" value="100"/><Parameter name="patch_cells_x" type="int" value="25"/></ParameterList>
  <ParameterList name="Boundary"><Parameter name="x_low" type="string" value="reflecting"/><Parameter name="x_high" type="string" value="outflow"/></ParameterList>
  <ParameterList name="Initial Condition"><Parameter name="type" type="string" value="shock_tube"/>
    <ParameterList name="Shock Tube"><Parameter name="position" type="double" value="0.5"/><Parameter name="high_density" type="double" value="1"/><Parameter name="high_pressure" type="double" value="1"/></ParameterList>
  </ParameterList>
</ParameterList>
