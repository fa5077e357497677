<!-- Constant-volume adiabatic explosion of HMX (SPEC §3): a uniform, still 8 x 8 periodic (1 mm square, four patches)
     block of HMX at 1900 kg/m3 and T0 = 1000 K reacts with the Tarver 3-step chemistry through
     the solver's Strang splitting. Every cell is the same closed system, so max_temperature in
     history.csv is T(t) of one cell; thermal runaway (T = 2000 K) comes at 5.776e-7 s
     (unit_tests/test_tarver.cpp checks it against an independent integration). final_gas_mass
     is F(t) = integral of rho Y4 dA in kg/m.
     Plot: python3 scripts/plot_history.py output/verification/adiabatic_explosion -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="1.2e-6"/>
    <Parameter name="max_dt" type="double" value="1e-9"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="2"/>
    <Parameter name="cells_x" type="int" value="8"/>
    <Parameter name="cells_y" type="int" value="8"/>
    <Parameter name="patch_cells_x" type="int" value="4"/>
    <Parameter name="patch_cells_y" type="int" value="4"/>
    <Parameter name="x_max" type="double" value="1e-3"/>
    <Parameter name="y_max" type="double" value="1e-3"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="periodic"/>
    <Parameter name="x_high" type="string" value="periodic"/>
    <Parameter name="y_low" type="string" value="periodic"/>
    <Parameter name="y_high" type="string" value="periodic"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="hmx_birch_murnaghan"/>
    <Parameter name="thermal" type="string" value="hmx_cp_table"/>
    <Parameter name="chemistry" type="string" value="tarver"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <ParameterList name="Uniform">
      <Parameter name="density" type="double" value="1900"/>
      <Parameter name="temperature" type="double" value="1000"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/verification/adiabatic_explosion"/>
    <Parameter name="progress_every" type="int" value="200"/>
  </ParameterList>
</ParameterList>
