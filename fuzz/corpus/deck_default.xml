<!-- The default deck: a 256x256 version of inputs/perf/riemann2d_config3.xml that finishes in
     seconds. 2D Riemann problem, configuration 3 (Lax & Liu, SIAM J. Sci. Comput. 19 (1998); Kurganov &
     Tadmor 2002): four shocks. Ideal gas gamma = 1.4 on [0,1]^2, outflow, to t = 0.3.
     Nondimensional values in SI slots. -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="0.3"/>
    <Parameter name="cfl" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="2"/>
    <Parameter name="cells_x" type="int" value="256"/>
    <Parameter name="cells_y" type="int" value="256"/>
    <Parameter name="patch_cells_x" type="int" value="16"/>
    <Parameter name="patch_cells_y" type="int" value="16"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="ideal_gas"/>
    <Parameter name="gamma" type="double" value="1.4"/>
    <Parameter name="cv" type="double" value="2.5"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <Parameter name="type" type="string" value="quadrants"/>
    <ParameterList name="Quadrants">
      <Parameter name="x_split" type="double" value="0.5"/>
      <Parameter name="y_split" type="double" value="0.5"/>
      <Parameter name="NE_density" type="double" value="1.5"/>
      <Parameter name="NE_pressure" type="double" value="1.5"/>
      <Parameter name="NW_density" type="double" value="0.5323"/>
      <Parameter name="NW_velocity_x" type="double" value="1.206"/>
      <Parameter name="NW_pressure" type="double" value="0.3"/>
      <Parameter name="SW_density" type="double" value="0.138"/>
      <Parameter name="SW_velocity_x" type="double" value="1.206"/>
      <Parameter name="SW_velocity_y" type="double" value="1.206"/>
      <Parameter name="SW_pressure" type="double" value="0.029"/>
      <Parameter name="SE_density" type="double" value="0.5323"/>
      <Parameter name="SE_velocity_y" type="double" value="1.206"/>
      <Parameter name="SE_pressure" type="double" value="0.3"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/default"/>
    <Parameter name="field_interval" type="double" value="0.1"/>
    <Parameter name="progress_every" type="int" value="25"/>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="diagonal">
      <Parameter name="start_x" type="double" value="0"/>
      <Parameter name="start_y" type="double" value="0"/>
      <Parameter name="end_x" type="double" value="1"/>
      <Parameter name="end_y" type="double" value="1"/>
      <Parameter name="points" type="int" value="200"/>
      <Parameter name="every" type="int" value="25"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
