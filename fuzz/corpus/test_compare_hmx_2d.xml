<!-- A 2D HMX deck for the cross-checks (OpenMP vs Serial space, 2 ranks vs 1) of the material
     paths: Birch-Murnaghan EOS, elastic-plastic strength with the melt switch, conduction and
     Tarver chemistry; a reflecting wall (shear stresses flip there), a piston and outflow;
     quadrants that shock, shear and react (the NE quadrant starts near 1500 K). 40 steps. -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="1"/>
    <Parameter name="max_steps" type="int" value="40"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="64"/>
    <Parameter name="cells_y" type="int" value="48"/>
    <Parameter name="patch_cells_x" type="int" value="16"/>
    <Parameter name="patch_cells_y" type="int" value="16"/>
    <Parameter name="x_max" type="double" value="64e-6"/>
    <Parameter name="y_max" type="double" value="48e-6"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="reflecting"/>
    <Parameter name="y_high" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="1000"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="hmx_birch_murnaghan"/>
    <Parameter name="thermal" type="string" value="hmx_cp_table"/>
    <Parameter name="strength" type="string" value="elastic_plastic"/>
    <Parameter name="melting" type="bool" value="true"/>
    <Parameter name="chemistry" type="string" value="tarver"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <Parameter name="type" type="string" value="quadrants"/>
    <ParameterList name="Quadrants">
      <Parameter name="x_split" type="double" value="40e-6"/>
      <Parameter name="y_split" type="double" value="20e-6"/>
      <Parameter name="NE_density" type="double" value="2100"/>
      <Parameter name="NE_pressure" type="double" value="9e9"/>
      <Parameter name="NW_density" type="double" value="1900"/>
      <Parameter name="NW_velocity_x" type="double" value="300"/>
      <Parameter name="NW_pressure" type="double" value="1e8"/>
      <Parameter name="SW_density" type="double" value="1900"/>
      <Parameter name="SW_pressure" type="double" value="0"/>
      <Parameter name="SE_density" type="double" value="2000"/>
      <Parameter name="SE_velocity_y" type="double" value="-300"/>
      <Parameter name="SE_pressure" type="double" value="3e9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="out"/>
    <Parameter name="progress_every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
