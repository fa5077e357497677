<!-- Hugoniot verification, Estane (SPEC §2.2 Us-Up EOS, no strength): a piston drives a planar shock
     into Estane at rest (1190 kg/m3, p = 0, T = 298.14 K) through x = 0. The shock speed and the
     shocked state must match the Rankine-Hugoniot state of the same EOS
     (unit_tests/test_hugoniot.cpp runs this deck at Up = 500, 1500, 2500 m/s).
     Plot: python3 scripts/plot_hugoniot.py output/verification/hugoniot_estane -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="1e-7"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="dimensions" type="int" value="1"/>
    <Parameter name="cells_x" type="int" value="1000"/>
    <Parameter name="patch_cells_x" type="int" value="50"/>
    <Parameter name="x_max" type="double" value="1e-3"/>
  </ParameterList>
  <ParameterList name="Boundary">
    <Parameter name="x_low" type="string" value="piston"/>
    <Parameter name="piston_speed" type="double" value="1500"/>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="eos" type="string" value="us_up"/>
    <Parameter name="thermal" type="string" value="constant_cv"/>
    <Parameter name="cv" type="double" value="2076"/>
    <Parameter name="reference_temperature" type="double" value="298.14"/>
    <Parameter name="conduction" type="bool" value="false"/>
  </ParameterList>
  <ParameterList name="Initial Condition">
    <ParameterList name="Uniform">
      <Parameter name="density" type="double" value="1190"/>
      <Parameter name="pressure" type="double" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="directory" type="string" value="output/verification/hugoniot_estane"/>
    <Parameter name="progress_every" type="int" value="500"/>
  </ParameterList>
</ParameterList>
