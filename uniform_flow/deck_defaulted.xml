<ParameterList name="pbxshock">
  <ParameterList id="5" name="Time">
    <Parameter docString="Simulated time at which the run stops." id="0" isDefault="false" isUsed="true" name="end_time" type="double" value="2.00000000000000011e-01"/>
    <Parameter docString="Largest number of time steps; the run stops there (with a final checkpoint)." id="1" isDefault="false" isUsed="true" name="max_steps" type="int" value="1000000"/>
    <Parameter docString="CFL number: dt = cfl / max over cells of sum_d (|u_d| + c) / dx_d." id="2" isDefault="false" isUsed="true" name="cfl" type="double" value="5.00000000000000000e-01"/>
    <Parameter docString="Largest time step, below the stability limits (0: none); resolves slow processes such as an adiabatic explosion in a still material." id="3" isDefault="false" isUsed="true" name="max_dt" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Wall-clock limit; the run checkpoints and stops when it is reached (0: none)." id="4" isDefault="false" isUsed="true" name="max_wall_seconds" type="double" value="0.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="7" name="Numerics">
    <Parameter docString="Bias of the ENO3 stencil choice toward the upwind-centred stencil (Shu 1990); 1 is classical ENO, which loses accuracy at smooth inflection points (docs/numerics.md)." id="6" isDefault="false" isUsed="true" name="eno3_bias" type="double" value="2.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="21" name="Mesh">
    <Parameter docString="Number of space dimensions (1, 2 or 3; 2D runs are the default)." id="8" isDefault="false" isUsed="true" name="dimensions" type="int" value="2"/>
    <Parameter docString="Base-level cells along x (ignored beyond `dimensions`)." id="9" isDefault="false" isUsed="true" name="cells_x" type="int" value="24"/>
    <Parameter docString="Interior cells of a patch along x; must divide cells_x." id="10" isDefault="false" isUsed="true" name="patch_cells_x" type="int" value="8"/>
    <Parameter docString="Lower domain bound along x." id="11" isDefault="false" isUsed="true" name="x_min" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Upper domain bound along x." id="12" isDefault="false" isUsed="true" name="x_max" type="double" value="1.00000000000000000e+00"/>
    <Parameter docString="Base-level cells along y (ignored beyond `dimensions`)." id="13" isDefault="false" isUsed="true" name="cells_y" type="int" value="16"/>
    <Parameter docString="Interior cells of a patch along y; must divide cells_y." id="14" isDefault="false" isUsed="true" name="patch_cells_y" type="int" value="8"/>
    <Parameter docString="Lower domain bound along y." id="15" isDefault="false" isUsed="true" name="y_min" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Upper domain bound along y." id="16" isDefault="false" isUsed="true" name="y_max" type="double" value="1.00000000000000000e+00"/>
    <Parameter docString="Base-level cells along z (ignored beyond `dimensions`)." id="17" isDefault="false" isUsed="true" name="cells_z" type="int" value="1"/>
    <Parameter docString="Interior cells of a patch along z; must divide cells_z." id="18" isDefault="false" isUsed="true" name="patch_cells_z" type="int" value="1"/>
    <Parameter docString="Lower domain bound along z." id="19" isDefault="false" isUsed="true" name="z_min" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Upper domain bound along z." id="20" isDefault="false" isUsed="true" name="z_max" type="double" value="1.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="29" name="Boundary">
    <Parameter docString="Condition on the x_low side." id="22" isDefault="false" isUsed="true" name="x_low" type="string" value="periodic"/>
    <Parameter docString="Condition on the x_high side." id="23" isDefault="false" isUsed="true" name="x_high" type="string" value="periodic"/>
    <Parameter docString="Condition on the y_low side." id="24" isDefault="false" isUsed="true" name="y_low" type="string" value="periodic"/>
    <Parameter docString="Condition on the y_high side." id="25" isDefault="false" isUsed="true" name="y_high" type="string" value="periodic"/>
    <Parameter docString="Condition on the z_low side." id="26" isDefault="false" isUsed="true" name="z_low" type="string" value="outflow"/>
    <Parameter docString="Condition on the z_high side." id="27" isDefault="false" isUsed="true" name="z_high" type="string" value="outflow"/>
    <Parameter docString="Speed of the material pushed in through every `piston` side (Up)." id="28" isDefault="false" isUsed="true" name="piston_speed" type="double" value="0.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="78" name="Material">
    <Parameter docString="Equation of state. ideal/stiffened gas: p = (gamma-1) rho e - gamma p_inf; hmx_birch_murnaghan: Mie-Grueneisen on a Birch-Murnaghan cold curve (sublist Birch-Murnaghan); us_up: linear Us-Up Mie-Grueneisen (sublist Us-Up)." id="30" isDefault="false" isUsed="true" name="eos" type="string" value="ideal_gas"/>
    <Parameter docString="Ratio of specific heats (stiffened gas: the Grueneisen-like exponent; water 4.4)." id="31" isDefault="false" isUsed="true" name="gamma" type="double" value="1.39999999999999991e+00"/>
    <Parameter docString="Stiffening pressure of the stiffened gas (water 6e8); must be 0 for ideal_gas." id="32" isDefault="false" isUsed="true" name="p_inf" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Thermal model. constant_cv: T = T0 + (e - e_cold)/cv; hmx_cp_table: the c_p(T) table of the four Tarver species (SPEC §2.1, Table A2), T0 = 298.15 K." id="33" isDefault="false" isUsed="true" name="thermal" type="string" value="constant_cv"/>
    <Parameter docString="Specific heat at constant volume (constant_cv; Estane 2076)." id="34" isDefault="false" isUsed="true" name="cv" type="double" value="7.18000000000000000e+02"/>
    <Parameter docString="T0 of constant_cv: the temperature at e = e_cold (Estane 298.14; gases 0)." id="35" isDefault="false" isUsed="true" name="reference_temperature" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Thermal conductivity of constant_cv (Estane 0.14); 0 switches conduction off. hmx_cp_table uses the table's k(T, Y)." id="36" isDefault="false" isUsed="true" name="conductivity" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Solve k lap T (explicitly) when the conductivity is non-zero." id="37" isDefault="false" isUsed="true" name="conduction" type="bool" value="true"/>
    <Parameter docString="Strength model: none (fluid); elastic_plastic: J2 perfect plasticity with radial return (sublist Elastic Plastic); maxwell: generalized Maxwell viscoelasticity (sublist Maxwell)." id="38" isDefault="false" isUsed="true" name="strength" type="string" value="none"/>
    <Parameter docString="HMX melt switch: above Tm(p) the strength is replaced by a Newtonian liquid (sublist Melt)." id="39" isDefault="false" isUsed="true" name="melting" type="bool" value="false"/>
    <Parameter docString="Reaction model: Tarver 3-step (needs thermal = hmx_cp_table)." id="40" isDefault="false" isUsed="true" name="chemistry" type="string" value="none"/>
    <ParameterList id="47" name="Birch-Murnaghan">
      <Parameter docString="Reference density 1/V0." id="41" isDefault="false" isUsed="true" name="density0" type="double" value="1.90000000000000000e+03"/>
      <Parameter docString="Bulk modulus at V0." id="42" isDefault="false" isUsed="true" name="K0" type="double" value="1.65000000000000000e+10"/>
      <Parameter docString="Pressure derivative of the bulk modulus." id="43" isDefault="false" isUsed="true" name="K0_prime" type="double" value="8.69999999999999929e+00"/>
      <Parameter docString="Grueneisen parameter at V0." id="44" isDefault="false" isUsed="true" name="Gamma0" type="double" value="1.30000000000000004e+00"/>
      <Parameter docString="Slope of Gamma in V/V0 (b = -Z)." id="45" isDefault="false" isUsed="true" name="Z" type="double" value="2.00000000000000011e-01"/>
      <Parameter docString="Cold energy at V0 (zero at T0 = 298.15 K)." id="46" isDefault="false" isUsed="true" name="e0" type="double" value="0.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="52" name="Us-Up">
      <Parameter docString="Reference density." id="48" isDefault="false" isUsed="true" name="density0" type="double" value="1.19000000000000000e+03"/>
      <Parameter docString="Bulk sound speed." id="49" isDefault="false" isUsed="true" name="c0" type="double" value="1.75000000000000000e+03"/>
      <Parameter docString="Slope of the Us-Up line." id="50" isDefault="false" isUsed="true" name="s" type="double" value="2.20000000000000018e+00"/>
      <Parameter docString="Grueneisen parameter at rho0." id="51" isDefault="false" isUsed="true" name="Gamma0" type="double" value="1.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="55" name="Elastic Plastic">
      <Parameter docString="Shear modulus G." id="53" isDefault="false" isUsed="true" name="shear_modulus" type="double" value="1.00000000000000000e+10"/>
      <Parameter docString="J2 yield stress sigma_Y (sqrt(3/2 S:S) &lt;= sigma_Y)." id="54" isDefault="false" isUsed="true" name="yield_stress" type="double" value="2.60000000000000000e+08"/>
    </ParameterList>
    <ParameterList id="64" name="Maxwell">
      <Parameter docString="Number of Prony branches n (besides the rubbery G_0)." id="56" isDefault="false" isUsed="true" name="branches" type="int" value="22"/>
      <Parameter docString="G_g = G(t = 0)." id="57" isDefault="false" isUsed="true" name="glassy_modulus" type="double" value="1.00000000000000000e+09"/>
      <Parameter docString="G_0 = G(t -> infinity)." id="58" isDefault="false" isUsed="true" name="rubbery_modulus" type="double" value="2.00000000000000000e+06"/>
      <Parameter docString="Shortest relaxation time." id="59" isDefault="false" isUsed="true" name="tau_min" type="double" value="9.99999999999999939e-12"/>
      <Parameter docString="Longest relaxation time." id="60" isDefault="false" isUsed="true" name="tau_max" type="double" value="1.00000000000000000e+10"/>
      <Parameter docString="Lump branches that are elastic or viscous on the run's time scales (see docs/materials.md)." id="61" isDefault="false" isUsed="true" name="lumping" type="bool" value="true"/>
      <Parameter docString="A branch with tau > factor x Time/end_time joins the elastic branch." id="62" isDefault="false" isUsed="true" name="lump_elastic_factor" type="double" value="1.00000000000000000e+02"/>
      <Parameter docString="A branch with tau below this becomes a viscosity G tau (0: none)." id="63" isDefault="false" isUsed="true" name="lump_viscous_below" type="double" value="0.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="73" name="Melt">
      <Parameter docString="Melting temperature at p_ref." id="65" isDefault="false" isUsed="true" name="Tm0" type="double" value="5.51000000000000000e+02"/>
      <Parameter docString="Reference pressure." id="66" isDefault="false" isUsed="true" name="p_ref" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure scale a'." id="67" isDefault="false" isUsed="true" name="a" type="double" value="3.05000000000000000e+08"/>
      <Parameter docString="Exponent c'." id="68" isDefault="false" isUsed="true" name="c" type="double" value="3.27000000000000002e+00"/>
      <Parameter docString="mu(T, p): arrhenius mu_ref exp(E/R (1/T - 1/T_ref)), or constant mu_ref." id="69" isDefault="false" isUsed="true" name="viscosity_law" type="string" value="arrhenius"/>
      <Parameter docString="Liquid viscosity at T_ref (placeholder)." id="70" isDefault="false" isUsed="true" name="mu_ref" type="double" value="1.00000000000000002e-03"/>
      <Parameter docString="E of the Arrhenius law (placeholder)." id="71" isDefault="false" isUsed="true" name="activation_energy" type="double" value="1.00000000000000000e+04"/>
      <Parameter docString="Reference temperature of the Arrhenius law." id="72" isDefault="false" isUsed="true" name="T_ref" type="double" value="5.51000000000000000e+02"/>
    </ParameterList>
    <ParameterList id="77" name="Tarver">
      <Parameter docString="Absolute error tolerance on each mass fraction per substep." id="74" isDefault="false" isUsed="true" name="atol_mass_fraction" type="double" value="9.99999999999999955e-07"/>
      <Parameter docString="Relative error tolerance on T per substep." id="75" isDefault="false" isUsed="true" name="rtol_temperature" type="double" value="1.00000000000000008e-05"/>
      <Parameter docString="Largest number of RKF45 substeps per cell per half step; beyond it the run stops and names the cell." id="76" isDefault="false" isUsed="true" name="max_substeps" type="int" value="20000"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="125" name="Initial Condition">
    <Parameter docString="Kind of initial condition." id="79" isDefault="false" isUsed="true" name="type" type="string" value="uniform"/>
    <ParameterList id="86" name="Uniform">
      <Parameter docString="Density everywhere." id="80" isDefault="false" isUsed="true" name="density" type="double" value="1.30000000000000004e+00"/>
      <Parameter docString="x velocity everywhere." id="81" isDefault="false" isUsed="true" name="velocity_x" type="double" value="6.99999999999999956e-01"/>
      <Parameter docString="y velocity everywhere." id="82" isDefault="false" isUsed="true" name="velocity_y" type="double" value="-4.00000000000000022e-01"/>
      <Parameter docString="z velocity everywhere." id="83" isDefault="false" isUsed="true" name="velocity_z" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure everywhere." id="84" isDefault="false" isUsed="true" name="pressure" type="double" value="2.00000000000000000e+00"/>
      <Parameter docString="When positive, the state is set by density and temperature (the pressure is ignored): e = e_cold(rho) + e_th(T) of the pure material." id="85" isDefault="false" isUsed="true" name="temperature" type="double" value="0.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="95" name="Shock Tube">
      <Parameter docString="Axis normal to the initial discontinuity." id="87" isDefault="false" isUsed="true" name="direction" type="string" value="x"/>
      <Parameter docString="Position of the discontinuity along `direction`." id="88" isDefault="false" isUsed="true" name="position" type="double" value="5.00000000000000000e-01"/>
      <Parameter docString="Density on the low-coordinate side." id="89" isDefault="false" isUsed="true" name="low_density" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Velocity along the tube on the low-coordinate side." id="90" isDefault="false" isUsed="true" name="low_velocity" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure on the low-coordinate side." id="91" isDefault="false" isUsed="true" name="low_pressure" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Density on the high-coordinate side." id="92" isDefault="false" isUsed="true" name="high_density" type="double" value="1.25000000000000000e-01"/>
      <Parameter docString="Velocity along the tube on the high-coordinate side." id="93" isDefault="false" isUsed="true" name="high_velocity" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure on the high-coordinate side." id="94" isDefault="false" isUsed="true" name="high_pressure" type="double" value="1.00000000000000006e-01"/>
    </ParameterList>
    <ParameterList id="118" name="Quadrants">
      <Parameter docString="x of the corner where the quadrants meet." id="96" isDefault="false" isUsed="true" name="x_split" type="double" value="5.00000000000000000e-01"/>
      <Parameter docString="y of the corner." id="97" isDefault="false" isUsed="true" name="y_split" type="double" value="5.00000000000000000e-01"/>
      <Parameter docString="Density in the NE quadrant." id="98" isDefault="false" isUsed="true" name="NE_density" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="x velocity in the NE quadrant." id="99" isDefault="false" isUsed="true" name="NE_velocity_x" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="y velocity in the NE quadrant." id="100" isDefault="false" isUsed="true" name="NE_velocity_y" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="z velocity in the NE quadrant." id="101" isDefault="false" isUsed="true" name="NE_velocity_z" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure in the NE quadrant." id="102" isDefault="false" isUsed="true" name="NE_pressure" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Density in the NW quadrant." id="103" isDefault="false" isUsed="true" name="NW_density" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="x velocity in the NW quadrant." id="104" isDefault="false" isUsed="true" name="NW_velocity_x" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="y velocity in the NW quadrant." id="105" isDefault="false" isUsed="true" name="NW_velocity_y" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="z velocity in the NW quadrant." id="106" isDefault="false" isUsed="true" name="NW_velocity_z" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure in the NW quadrant." id="107" isDefault="false" isUsed="true" name="NW_pressure" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Density in the SW quadrant." id="108" isDefault="false" isUsed="true" name="SW_density" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="x velocity in the SW quadrant." id="109" isDefault="false" isUsed="true" name="SW_velocity_x" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="y velocity in the SW quadrant." id="110" isDefault="false" isUsed="true" name="SW_velocity_y" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="z velocity in the SW quadrant." id="111" isDefault="false" isUsed="true" name="SW_velocity_z" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure in the SW quadrant." id="112" isDefault="false" isUsed="true" name="SW_pressure" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Density in the SE quadrant." id="113" isDefault="false" isUsed="true" name="SE_density" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="x velocity in the SE quadrant." id="114" isDefault="false" isUsed="true" name="SE_velocity_x" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="y velocity in the SE quadrant." id="115" isDefault="false" isUsed="true" name="SE_velocity_y" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="z velocity in the SE quadrant." id="116" isDefault="false" isUsed="true" name="SE_velocity_z" type="double" value="0.00000000000000000e+00"/>
      <Parameter docString="Pressure in the SE quadrant." id="117" isDefault="false" isUsed="true" name="SE_pressure" type="double" value="1.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="124" name="Isentropic Vortex">
      <Parameter docString="Vortex strength beta." id="119" isDefault="false" isUsed="true" name="strength" type="double" value="5.00000000000000000e+00"/>
      <Parameter docString="Initial centre, x." id="120" isDefault="false" isUsed="true" name="x_center" type="double" value="5.00000000000000000e+00"/>
      <Parameter docString="Initial centre, y." id="121" isDefault="false" isUsed="true" name="y_center" type="double" value="5.00000000000000000e+00"/>
      <Parameter docString="Ambient x velocity." id="122" isDefault="false" isUsed="true" name="velocity_x" type="double" value="1.00000000000000000e+00"/>
      <Parameter docString="Ambient y velocity." id="123" isDefault="false" isUsed="true" name="velocity_y" type="double" value="1.00000000000000000e+00"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="132" name="Output">
    <Parameter docString="Output directory (created if missing)." id="126" isDefault="false" isUsed="true" name="directory" type="string" value="uniform_flow"/>
    <Parameter docString="Simulated time between HDF5 field dumps (0: initial and final fields only)." id="127" isDefault="false" isUsed="true" name="field_interval" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Steps between rows of the time series history.csv." id="128" isDefault="false" isUsed="true" name="history_every" type="int" value="1"/>
    <Parameter docString="Steps between progress lines on standard output." id="129" isDefault="false" isUsed="true" name="progress_every" type="int" value="100000"/>
    <Parameter docString="Steps between checkpoints (0: only the final one, always written)." id="130" isDefault="false" isUsed="true" name="checkpoint_every" type="int" value="0"/>
    <Parameter docString='Checkpoint file to restart from ("" for a fresh start). The rest of the deck must describe the same mesh.' id="131" isDefault="false" isUsed="true" name="restart_from" type="string" value=""/>
  </ParameterList>
  <ParameterList id="133" name="Probes"/>
  <Validators/>
</ParameterList>

