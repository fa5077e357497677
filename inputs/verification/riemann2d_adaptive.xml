<!-- An adaptive run: the 2D Riemann problem, configuration 3 (Lax & Liu, SIAM J. Sci. Comput. 19
     (1998); Kurganov & Tadmor 2002), four shocks, ideal gas gamma = 1.4 on [0,1]^2, outflow, to
     t = 0.3. 128^2 base cells in patches of 16^2, refined up to level 2 (512^2 at the finest)
     where the density jumps by more than 10 % between neighbouring cells, regridded every 5
     steps. About 25 s on 2 cores, 2.9 times faster than the uniform 512^2 run
     (inputs/perf/riemann2d_config3.xml; perf/RESULTS.md). The maps include the `level` field;
     open the .xmf files in ParaView to see the patches of every level. -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="0.3"/>
    <Parameter name="cfl" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="2"/>
    <Parameter name="cells_x" type="int" value="128"/>
    <Parameter name="cells_y" type="int" value="128"/>
    <Parameter name="patch_cells_x" type="int" value="16"/>
    <Parameter name="patch_cells_y" type="int" value="16"/>
    <Parameter name="max_level" type="int" value="2"/>
  </ParameterList>
  <ParameterList name="Refinement">
    <Parameter name="regrid_every" type="int" value="5"/>
    <Parameter name="density_jump" type="double" value="0.1"/>
    <Parameter name="coarsen_fraction" type="double" value="0.25"/>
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
    <Parameter name="directory" type="string" value="output/riemann2d_adaptive"/>
    <Parameter name="field_interval" type="double" value="0.1"/>
    <Parameter name="progress_every" type="int" value="100"/>
    <Parameter name="plots" type="bool" value="true"/>
    <Parameter name="maps" type="string" value="density,pressure,schlieren,level"/>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="diagonal">
      <Parameter name="start_x" type="double" value="0"/>
      <Parameter name="start_y" type="double" value="0"/>
      <Parameter name="end_x" type="double" value="1"/>
      <Parameter name="end_y" type="double" value="1"/>
      <Parameter name="points" type="int" value="200"/>
      <Parameter name="every" type="int" value="50"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
