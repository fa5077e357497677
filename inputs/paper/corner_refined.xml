<!-- inputs/paper/corner.xml (SPEC §6, case 1: the 90-degree notch, Up = 2500 m/s, HMX with
     strength, melt and Tarver below, Estane with Maxwell stresses above, to 15 ns) on an
     adaptive mesh of 4 levels: base cells of 5 um (40 x 24), patches of 20 x 12, finest
     0.625 um. Every interface's levelset band is kept on the finest level; shocks refine by
     the density criterion (a relative jump of 0.1 between cells), with a buffer of 3 cells
     around them (Refinement/buffer_cells; at CFL 0.5 a front crosses 2.5 cells between the
     regrids every 5 steps). 0.4 um, the uniform deck's spacing, does not tile into 4 levels
     of even patches of at least 12 cells (500 = 4 x 125).
     Against the same deck uniform at 0.625 um (perf/RESULTS.md, "Cell centres independent of
     the patch layout"; 2 cores): 1.82 times fewer cell-updates; F(15 ns) 0.38 times the
     uniform run's and the hottest HMX cell 2 % cooler (the uniform run with the notch moved
     by 1e-15 m gives 0.21 times the F and loses all its debonding: F this early in ignition,
     and the debonding at cohesive strength 0, are that sensitive), and the binder's peak
     temperature 3.5 % lower, not understood yet (docs/refinement.md, "Not built yet"). Take
     its F(t) as an order of magnitude.
     Run: ./build/openmp/pbxshock inputs/paper/corner_refined.xml   (README.md; outputs:
     docs/output.md; multi-level dumps: docs/refinement.md) -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="15e-9"/>
    <Parameter name="cfl" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="40"/>
    <Parameter name="cells_y" type="int" value="24"/>
    <Parameter name="patch_cells_x" type="int" value="20"/>
    <Parameter name="patch_cells_y" type="int" value="12"/>
    <Parameter name="max_level" type="int" value="3"/>
    <Parameter name="x_max" type="double" value="200e-6"/>
    <Parameter name="y_max" type="double" value="120e-6"/>
  </ParameterList>
  <ParameterList name="Refinement">
    <Parameter name="regrid_every" type="int" value="5"/>
    <Parameter name="density_jump" type="double" value="0.1"/>
    <Parameter name="buffer_cells" type="int" value="3"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="reflecting"/>
    <Parameter name="x_high" type="string" value="reflecting"/>
    <Parameter name="y_low" type="string" value="outflow"/>
    <Parameter name="y_high" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="2500"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <ParameterList name="below">
      <Parameter name="type" type="string" value="half_plane"/>
      <Parameter name="y" type="double" value="80e-6"/>
    </ParameterList>
    <ParameterList name="above">
      <Parameter name="type" type="string" value="half_plane"/>
      <Parameter name="y" type="double" value="80e-6"/>
      <Parameter name="normal_y" type="double" value="-1"/>
    </ParameterList>
    <ParameterList name="notch">
      <Parameter name="type" type="string" value="v_notch"/>
      <Parameter name="x" type="double" value="100e-6"/>
      <Parameter name="y" type="double" value="50e-6"/>
      <Parameter name="axis_x" type="double" value="0"/>
      <Parameter name="axis_y" type="double" value="1"/>
      <Parameter name="opening_angle" type="double" value="90"/>
    </ParameterList>
    <ParameterList name="crystal">
      <Parameter name="type" type="string" value="difference"/>
      <Parameter name="of" type="string" value="below, notch"/>
    </ParameterList>
    <ParameterList name="binder">
      <Parameter name="type" type="string" value="union"/>
      <Parameter name="of" type="string" value="above, notch"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="hmx">
      <Parameter name="region" type="string" value="crystal"/>
      <Parameter name="eos" type="string" value="hmx_birch_murnaghan"/>
      <Parameter name="thermal" type="string" value="hmx_cp_table"/>
      <Parameter name="strength" type="string" value="elastic_plastic"/>
      <Parameter name="melting" type="bool" value="true"/>
      <Parameter name="chemistry" type="string" value="tarver"/>
      <ParameterList name="Initial Condition">
        <ParameterList name="Uniform">
          <Parameter name="density" type="double" value="1900"/>
          <Parameter name="pressure" type="double" value="0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
    <ParameterList name="estane">
      <Parameter name="region" type="string" value="binder"/>
      <Parameter name="eos" type="string" value="us_up"/>
      <Parameter name="cv" type="double" value="2076"/>
      <Parameter name="reference_temperature" type="double" value="298.14"/>
      <Parameter name="conductivity" type="double" value="0.14"/>
      <Parameter name="strength" type="string" value="maxwell"/>
      <ParameterList name="Initial Condition">
        <ParameterList name="Uniform">
          <Parameter name="density" type="double" value="1190"/>
          <Parameter name="pressure" type="double" value="0"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/paper/corner_refined"/>
    <Parameter name="field_interval" type="double" value="5e-9"/>
    <Parameter name="history_every" type="int" value="5"/>
    <Parameter name="progress_every" type="int" value="50"/>
    <Parameter name="checkpoint_every" type="int" value="500"/>
    <Parameter name="plots" type="bool" value="true"/>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="centreline">
      <Parameter name="start_x" type="double" value="100e-6"/>
      <Parameter name="start_y" type="double" value="0"/>
      <Parameter name="end_x" type="double" value="100e-6"/>
      <Parameter name="end_y" type="double" value="120e-6"/>
      <Parameter name="points" type="int" value="192"/>
      <Parameter name="every" type="int" value="10"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
