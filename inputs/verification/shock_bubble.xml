<!-- Issue 9: the 2D air-helium shock-bubble interaction of Haas & Sturtevant (JFM 181, 1987),
     as computed by Quirk & Karni (JFM 318, 1996). A Mach 1.22 shock in air (gamma 1.4,
     1.225 kg/m^3, 101325 Pa) runs in -x onto a cylinder of helium with 28 % air by mass
     (gamma 1.648, density 0.182 of the air's, the same pressure), D = 50 mm, centred on the
     lower boundary at x = 150 mm. The lower boundary is the axis of symmetry (reflecting), the
     upper one the tube wall, 45 mm from the axis (the experiment's tube is 89 mm wide). The
     post-shock air (1.37636 x the density, 1.56980 x the pressure, 113.524 m/s in -x, from the
     normal-shock relations at M = 1.22) starts 40 mm right of the bubble; the right boundary is
     zero gradient, so it keeps flowing in. 1 mm cells (50 per diameter), to 800 us.
     Outputs: the probe along the axis (probe_axis.csv), from which
     scripts/shock_bubble_points.py takes the characteristic points' velocities and plots
     their x-t paths, and pressure, density and schlieren maps with the interface drawn.
     Run: ./build/openmp/pbxshock inputs/verification/shock_bubble.xml  (about 2.5 min on 2 cores)
     then /usr/bin/python3 scripts/shock_bubble_points.py output/verification/shock_bubble -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="800e-6"/>
    <Parameter name="cfl" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="225"/>
    <Parameter name="cells_y" type="int" value="45"/>
    <Parameter name="patch_cells_x" type="int" value="45"/>
    <Parameter name="patch_cells_y" type="int" value="45"/>
    <Parameter name="x_max" type="double" value="0.225"/>
    <Parameter name="y_max" type="double" value="0.045"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="y_low" type="string" value="reflecting"/>
    <Parameter name="y_high" type="string" value="reflecting"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <ParameterList name="bubble">
      <Parameter name="type" type="string" value="circle"/>
      <Parameter name="x" type="double" value="0.15"/>
      <Parameter name="y" type="double" value="0"/>
      <Parameter name="radius" type="double" value="0.025"/>
    </ParameterList>
    <ParameterList name="tube">
      <Parameter name="type" type="string" value="rectangle"/>
      <Parameter name="x_low" type="double" value="-1"/>
      <Parameter name="y_low" type="double" value="-1"/>
      <Parameter name="x_high" type="double" value="1"/>
      <Parameter name="y_high" type="double" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="helium">
      <Parameter name="region" type="string" value="bubble"/>
      <Parameter name="eos" type="string" value="ideal_gas"/>
      <Parameter name="gamma" type="double" value="1.648"/>
      <ParameterList name="Initial Condition">
        <ParameterList name="Uniform">
          <Parameter name="density" type="double" value="0.22295"/>
          <Parameter name="pressure" type="double" value="101325"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
    <ParameterList name="air">
      <Parameter name="region" type="string" value="tube"/>
      <Parameter name="eos" type="string" value="ideal_gas"/>
      <Parameter name="gamma" type="double" value="1.4"/>
      <ParameterList name="Initial Condition">
        <Parameter name="type" type="string" value="shock_tube"/>
        <ParameterList name="Shock Tube">
          <Parameter name="position" type="double" value="0.215"/>
          <Parameter name="low_density" type="double" value="1.225"/>
          <Parameter name="low_pressure" type="double" value="101325"/>
          <Parameter name="high_density" type="double" value="1.6860459"/>
          <Parameter name="high_pressure" type="double" value="159059.985"/>
          <Parameter name="high_velocity" type="double" value="-113.5243"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/verification/shock_bubble"/>
    <Parameter name="field_interval" type="double" value="200e-6"/>
    <Parameter name="history_every" type="int" value="20"/>
    <Parameter name="progress_every" type="int" value="200"/>
    <Parameter name="checkpoint_every" type="int" value="1000"/>
    <Parameter name="plots" type="bool" value="true"/>
    <Parameter name="maps" type="string" value="pressure, density, schlieren"/>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="axis">
      <Parameter name="start_x" type="double" value="0.0005"/>
      <Parameter name="start_y" type="double" value="0.0005"/>
      <Parameter name="end_x" type="double" value="0.2245"/>
      <Parameter name="end_y" type="double" value="0.0005"/>
      <Parameter name="points" type="int" value="225"/>
      <Parameter name="every" type="int" value="4"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
