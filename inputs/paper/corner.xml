<!-- SPEC §6, case 1: a sharp concave corner. An HMX crystal (Birch-Murnaghan EOS, elastic-
     perfectly-plastic with the melt switch, Tarver chemistry) fills y < 80 um of a
     200 um x 120 um domain, less a V-notch that opens upward into it with its apex at
     (100, 50) um; the Estane binder (Us-Up EOS, generalized Maxwell) fills the rest, notch
     included. A piston on the top side drives the shock down through the binder onto the
     crystal; the corner focuses it into a hotspot.
     Deck parameters of the study: Geometry/notch/opening_angle (theta, 60/90/120 degrees) and
     Boundary/piston_speed (Up, 1500/2000/2500 m/s). Uniform mesh of 0.4 um (500 x 300 cells),
     to 15 ns. Outputs: F(t) (history.csv, final_gas_mass), the y-t probe along x = 100 um
     (probe_centreline.csv), fields at 5, 10 and 15 ns, and PNG maps of p, T, |V| and schlieren
     with the interfaces drawn (Output/plots). The HMX-Estane interface is bonded without
     cohesion (SPEC §4's default; no Interfaces list): it debonds wherever it is pulled, and
     surfaces that meet again become a contact. history.csv's debonded_length and the
     `debonded` field show where.
     Run: ./build/openmp/pbxshock inputs/paper/corner.xml   (README.md; outputs: docs/output.md) -->
<ParameterList name="pbxshock">
  <ParameterList name="Time">
    <Parameter name="end_time" type="double" value="15e-9"/>
    <Parameter name="cfl" type="double" value="0.5"/>
  </ParameterList>
  <ParameterList name="Mesh">
    <Parameter name="cells_x" type="int" value="500"/>
    <Parameter name="cells_y" type="int" value="300"/>
    <Parameter name="patch_cells_x" type="int" value="50"/>
    <Parameter name="patch_cells_y" type="int" value="50"/>
    <Parameter name="x_max" type="double" value="200e-6"/>
    <Parameter name="y_max" type="double" value="120e-6"/>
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
    <Parameter name="directory" type="string" value="output/paper/corner"/>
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
      <Parameter name="points" type="int" value="300"/>
      <Parameter name="every" type="int" value="10"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
