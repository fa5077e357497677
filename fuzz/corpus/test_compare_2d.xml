<!-- A 2D deck for the cross-checks (OpenMP vs Serial space, 2 ranks vs 1): shocks in both
     directions, every boundary kind in use (reflecting, piston, outflow), 60 steps. -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="10"/>
    <Parameter name="max_steps" type="int" value="60"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="96"/>
    <Parameter name="cells_y" type="int" value="64"/>
    <Parameter name="patch_cells_x" type="int" value="16"/>
    <Parameter name="patch_cells_y" type="int" value="16"/>
    <Parameter name="x_max" type="double" value="1.5"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="reflecting"/>
    <Parameter name="y_high" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <Parameter name="type" type="string" value="quadrants"/>
    <ParameterList name="Quadrants">
      <Parameter name="x_split" type="double" value="0.6"/>
      <Parameter name="y_split" type="double" value="0.4"/>
      <Parameter name="NE_density" type="double" value="1.5"/>
      <Parameter name="NE_pressure" type="double" value="1.5"/>
      <Parameter name="NW_density" type="double" value="0.5"/>
      <Parameter name="NW_velocity_x" type="double" value="1.2"/>
      <Parameter name="NW_pressure" type="double" value="0.3"/>
      <Parameter name="SW_density" type="double" value="0.14"/>
      <Parameter name="SW_pressure" type="double" value="0.03"/>
      <Parameter name="SE_density" type="double" value="0.5"/>
      <Parameter name="SE_velocity_y" type="double" value="1.2"/>
      <Parameter name="SE_pressure" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="out"/>
    <Parameter name="progress_every" type="int" value="20"/>
  </ParameterList>
</ParameterList>
