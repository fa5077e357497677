<!-- Elastic-plastic piston (SPEC §2.3; LANL ExactPack ep_piston, hypoelastic variant): a piston
     at 100 m/s drives into a Us-Up Mie-Grueneisen metal (rho0 2790 kg/m3, c0 5330 m/s, s 1.34,
     Gamma0 2) with J2 perfect plasticity (G 28.6 GPa, sigma_Y 0.26 GPa). An elastic precursor at
     the Hugoniot elastic limit runs ahead of the plastic wave. Compared at t = 1.2 us with
     unit_tests/data/ep_piston_up100_t1.2us.csv by unit_tests/test_elastic_plastic.cpp.
     Plot: python3 scripts/plot_ep_piston.py output/verification/ep_piston
     c_v only sets the output temperature (900 J/(kg K), an aluminium-like value). -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="1.2e-6"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="1"/>
    <Parameter name="cells_x" type="int" value="2000"/>
    <Parameter name="patch_cells_x" type="int" value="100"/>
    <Parameter name="x_max" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="100"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="us_up"/>
    <ParameterList name="Us-Up">
      <Parameter name="density0" type="double" value="2790"/>
      <Parameter name="c0" type="double" value="5330"/>
      <Parameter name="s" type="double" value="1.34"/>
      <Parameter name="Gamma0" type="double" value="2.0"/>
    </ParameterList>
    <Parameter name="cv" type="double" value="900"/>
    <Parameter name="strength" type="string" value="elastic_plastic"/>
    <ParameterList name="Elastic Plastic">
      <Parameter name="shear_modulus" type="double" value="28.6e9"/>
      <Parameter name="yield_stress" type="double" value="0.26e9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <ParameterList name="Uniform">
      <Parameter name="density" type="double" value="2790"/>
      <Parameter name="pressure" type="double" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/verification/ep_piston"/>
    <Parameter name="progress_every" type="int" value="500"/>
  </ParameterList>
  <ParameterList name="Probes">
    <ParameterList name="axis">
      <Parameter name="start_x" type="double" value="0"/>
      <Parameter name="end_x" type="double" value="0.01"/>
      <Parameter name="points" type="int" value="2000"/>
      <Parameter name="every" type="int" value="100000"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
