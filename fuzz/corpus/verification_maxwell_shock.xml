<!-- Viscoelastic shock (SPEC §2.2): a 500 m/s piston drives into Estane (Us-Up EOS) with the
     generalized Maxwell model and its default 22-branch box spectrum (a placeholder for measured
     data). Run with Maxwell/lumping true (default: the slow branches join the elastic one)
     and false (all 23 branches transported); unit_tests/test_viscoelastic.cpp checks that the
     two agree. Plot: python3 scripts/plot_fields.py output/verification/maxwell_shock -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="5e-8"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="1"/>
    <Parameter name="cells_x" type="int" value="400"/>
    <Parameter name="patch_cells_x" type="int" value="50"/>
    <Parameter name="x_max" type="double" value="2e-4"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="500"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="us_up"/>
    <Parameter name="cv" type="double" value="2076"/>
    <Parameter name="reference_temperature" type="double" value="298.14"/>
    <Parameter name="conductivity" type="double" value="0.14"/>
    <Parameter name="strength" type="string" value="maxwell"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <ParameterList name="Uniform">
      <Parameter name="density" type="double" value="1190"/>
      <Parameter name="pressure" type="double" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/verification/maxwell_shock"/>
    <Parameter name="progress_every" type="int" value="1000"/>
  </ParameterList>
</ParameterList>
