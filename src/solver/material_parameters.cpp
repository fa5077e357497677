// Deck interface of the material: a composition of EOS, thermal model, strength model and
// chemistry (SPEC §2), each with its constants in its own sublist. Defaults are SPEC's values
// for HMX (Birch-Murnaghan, cp table, elastic-plastic, melt, Tarver) and Estane (Us-Up, Maxwell).
#include "solver/material_parameters.hpp"

#include <cmath>

#include "core/error.hpp"
#include "flux/split_flux_divergence.hpp"
#include "solver/hmx_thermal_table.hpp"
#include "solver/maxwell_spectrum.hpp"

namespace pbxshock {

ListSpec material_parameters() {
  ListSpec s;
  s.name = "Material";
  s.doc = "The material that fills the domain (a deck with several uses Materials instead): a choice of EOS, thermal model, "
          "strength model and chemistry, each with its constants in the sublist of that name.";
  s.choice("eos", "ideal_gas", {"ideal_gas", "stiffened_gas", "hmx_birch_murnaghan", "us_up"},
           "Equation of state. ideal/stiffened gas: p = (gamma-1) rho e - gamma p_inf; hmx_birch_murnaghan: "
           "Mie-Grueneisen on a Birch-Murnaghan cold curve (sublist Birch-Murnaghan); us_up: linear Us-Up "
           "Mie-Grueneisen (sublist Us-Up).")
      .real("gamma", 1.4, "", "Ratio of specific heats (stiffened gas: the Grueneisen-like exponent; water 4.4).", 1, 100, true)
      .real("p_inf", 0, "Pa", "Stiffening pressure of the stiffened gas (water 6e8); must be 0 for ideal_gas.", 0)
      .choice("thermal", "constant_cv", {"constant_cv", "hmx_cp_table"},
              "Thermal model. constant_cv: T = T0 + (e - e_cold)/cv; hmx_cp_table: the c_p(T) table of the four "
              "Tarver species (SPEC §2.1, Table A2), T0 = 298.15 K.")
      .real("cv", 718, "J/(kg K)", "Specific heat at constant volume (constant_cv; Estane 2076).", 0, 1e9, true)
      .real("reference_temperature", 0, "K", "T0 of constant_cv: the temperature at e = e_cold (Estane 298.14; gases 0).", 0)
      .real("conductivity", 0, "W/(m K)", "Thermal conductivity of constant_cv (Estane 0.14); 0 switches conduction off. "
            "hmx_cp_table uses the table's k(T, Y).", 0)
      .flag("conduction", true, "Solve k lap T (explicitly) when the conductivity is non-zero.")
      .choice("strength", "none", {"none", "elastic_plastic", "maxwell"},
              "Strength model: none (fluid); elastic_plastic: J2 perfect plasticity with radial return (sublist "
              "Elastic Plastic); maxwell: generalized Maxwell viscoelasticity (sublist Maxwell).")
      .flag("melting", false, "HMX melt switch: above Tm(p) the strength is replaced by a Newtonian liquid (sublist Melt).")
      .choice("chemistry", "none", {"none", "tarver"}, "Reaction model: Tarver 3-step (needs thermal = hmx_cp_table).");
  ListSpec bm;
  bm.name = "Birch-Murnaghan";
  bm.doc = "HMX Mie-Grueneisen EOS on a 3rd-order Birch-Murnaghan cold curve (SPEC §2.1); Gamma(V) = Gamma0 + Z (1 - V/V0).";
  bm.real("density0", 1900, "kg/m^3", "Reference density 1/V0.", 0, 1e6, true)
      .real("K0", 16.5e9, "Pa", "Bulk modulus at V0.", 0, 1e13, true)
      .real("K0_prime", 8.7, "", "Pressure derivative of the bulk modulus.", 0)
      .real("Gamma0", 1.3, "", "Grueneisen parameter at V0.", 0)
      .real("Z", 0.2, "", "Slope of Gamma in V/V0 (b = -Z).")
      .real("e0", 0, "J/kg", "Cold energy at V0 (zero at T0 = 298.15 K).");
  ListSpec usup;
  usup.name = "Us-Up";
  usup.doc = "Linear Us-Up Mie-Grueneisen EOS, Us = c0 + s Up, rho Gamma = rho0 Gamma0 (SPEC §2.2; Estane defaults).";
  usup.real("density0", 1190, "kg/m^3", "Reference density.", 0, 1e6, true)
      .real("c0", 1750, "m/s", "Bulk sound speed.", 0, 1e6, true)
      .real("s", 2.2, "", "Slope of the Us-Up line.", 0)
      .real("Gamma0", 1.0, "", "Grueneisen parameter at rho0.", 0);
  ListSpec ep;
  ep.name = "Elastic Plastic";
  ep.doc = "Elastic-perfectly-plastic J2 model with radial return (SPEC §2.1; HMX defaults).";
  ep.real("shear_modulus", 10e9, "Pa", "Shear modulus G.", 0, 1e13, true)
      .real("yield_stress", 260e6, "Pa", "J2 yield stress sigma_Y (sqrt(3/2 S:S) <= sigma_Y).", 0, 1e13, true);
  ListSpec mx;
  mx.name = "Maxwell";
  mx.doc = "Generalized Maxwell model, G(t) = G_0 + sum_i G_i exp(-t/tau_i), one transported stress per branch. The default "
           "is SPEC §2.2's box spectrum, a PLACEHOLDER for measured Estane data: tau_i log-spaced from tau_min to tau_max, "
           "G_i = (G_glassy - G_rubbery)/branches.";
  mx.integer("branches", 22, "Number of Prony branches n (besides the rubbery G_0).", 1, 64)
      .real("glassy_modulus", 1.0e9, "Pa", "G_g = G(t = 0).", 0, 1e13, true)
      .real("rubbery_modulus", 2e6, "Pa", "G_0 = G(t -> infinity).", 0)
      .real("tau_min", 1e-11, "s", "Shortest relaxation time.", 0, 1e30, true)
      .real("tau_max", 1e10, "s", "Longest relaxation time.", 0, 1e30, true)
      .flag("lumping", true, "Lump branches that are elastic or viscous on the run's time scales (see docs/materials.md).")
      .real("lump_elastic_factor", 100, "", "A branch with tau > factor x Time/end_time joins the elastic branch.", 1)
      .real("lump_viscous_below", 0, "s", "A branch with tau below this becomes a viscosity G tau (0: none).", 0);
  ListSpec melt;
  melt.name = "Melt";
  melt.doc = "HMX melting (SPEC §2.1): Tm = Tm0 (1 + (p - p_ref)/a)^(1/c); above Tm, S = 2 mu D^d. The liquid "
             "viscosity values are PLACEHOLDERS (the source's Kroonblawd-Austin coefficients are not available).";
  melt.real("Tm0", 551, "K", "Melting temperature at p_ref.", 0, 1e6, true)
      .real("p_ref", 0, "Pa", "Reference pressure.")
      .real("a", 0.305e9, "Pa", "Pressure scale a'.", 0, 1e13, true)
      .real("c", 3.27, "", "Exponent c'.", 0, 1e3, true)
      .choice("viscosity_law", "arrhenius", {"arrhenius", "constant"}, "mu(T, p): arrhenius mu_ref exp(E/R (1/T - 1/T_ref)), or constant mu_ref.")
      .real("mu_ref", 1e-3, "Pa s", "Liquid viscosity at T_ref (placeholder).", 0)
      .real("activation_energy", 1e4, "J/mol", "E of the Arrhenius law (placeholder).", 0)
      .real("T_ref", 551, "K", "Reference temperature of the Arrhenius law.", 0, 1e6, true);
  ListSpec chem;
  chem.name = "Tarver";
  chem.doc = "Tarver 3-step chemistry (SPEC §3; rates and heats fixed there) integrated per cell by RKF45, Strang split.";
  chem.real("atol_mass_fraction", 1e-6, "", "Absolute error tolerance on each mass fraction per substep.", 0, 1, true)
      .real("rtol_temperature", 1e-5, "", "Relative error tolerance on T per substep.", 0, 1, true)
      .integer("max_substeps", 20000, "Largest number of RKF45 substeps per cell per half step; beyond it the run stops "
               "and names the cell.", 1, 100000000);
  s.sublist(bm).sublist(usup).sublist(ep).sublist(mx).sublist(melt).sublist(chem);
  return s;
}

MaterialModel read_material(const Teuchos::ParameterList& p, int dim, double end_time, std::string* log_summary,
                            const std::string& path) {
  MaterialModel m;
  const std::string base = path + "/";
  EosParams& e = m.eos;
  const auto eos = p.get<std::string>("eos");
  e.gamma = p.get<double>("gamma");
  e.p_inf = p.get<double>("p_inf");
  if (eos == "ideal_gas") {
    e.kind = EosKind::ideal_gas;
    if (e.p_inf != 0)
      throw InputError(base + "p_inf: " + number_text(e.p_inf) + " given, but an ideal_gas has p_inf = 0 (use eos stiffened_gas)");
  } else if (eos == "stiffened_gas") {
    e.kind = EosKind::stiffened_gas;
  } else if (eos == "hmx_birch_murnaghan") {
    const auto& b = p.sublist("Birch-Murnaghan");
    e.kind = EosKind::birch_murnaghan;
    e.rho0 = b.get<double>("density0");
    e.K0 = b.get<double>("K0");
    e.K0_prime = b.get<double>("K0_prime");
    e.gamma0 = b.get<double>("Gamma0");
    e.Z = b.get<double>("Z");
    e.e0 = b.get<double>("e0");
  } else {
    const auto& u = p.sublist("Us-Up");
    e.kind = EosKind::us_up;
    e.rho0 = u.get<double>("density0");
    e.c0 = u.get<double>("c0");
    e.s = u.get<double>("s");
    e.gamma0 = u.get<double>("Gamma0");
  }

  if (p.get<std::string>("thermal") == "hmx_cp_table") {
    m.thermal = hmx_thermal_table();
  } else {
    m.thermal.kind = ThermalKind::constant_cv;
    m.thermal.cv = p.get<double>("cv");
    m.thermal.T0 = p.get<double>("reference_temperature");
    m.thermal.k = p.get<double>("conductivity");
  }
  m.conduction = p.get<bool>("conduction") &&
                 (m.thermal.kind == ThermalKind::cp_table || m.thermal.k > 0);

  std::string summary;
  const auto strength = p.get<std::string>("strength");
  if (strength == "elastic_plastic") {
    const auto& ep = p.sublist("Elastic Plastic");
    m.strength.kind = StrengthKind::elastic_plastic;
    m.strength.n_branches = 1;
    m.strength.G[0] = ep.get<double>("shear_modulus");
    m.strength.inv_tau[0] = 0;
    m.strength.yield = ep.get<double>("yield_stress");
  } else if (strength == "maxwell") {
    const auto& mx = p.sublist("Maxwell");
    const double Gg = mx.get<double>("glassy_modulus"), G0 = mx.get<double>("rubbery_modulus");
    const double tmin = mx.get<double>("tau_min"), tmax = mx.get<double>("tau_max");
    if (!(Gg > G0)) throw InputError(base + "Maxwell/glassy_modulus: " + number_text(Gg) + " Pa must exceed rubbery_modulus " + number_text(G0) + " Pa");
    if (!(tmax >= tmin)) throw InputError(base + "Maxwell/tau_max: " + number_text(tmax) + " s is below tau_min " + number_text(tmin) + " s");
    LumpingRule rule;
    rule.enabled = mx.get<bool>("lumping");
    rule.elastic_above = mx.get<double>("lump_elastic_factor") * end_time;
    rule.viscous_below = mx.get<double>("lump_viscous_below");
    m.strength = lump_spectrum(box_spectrum(mx.get<int>("branches"), Gg, G0, tmin, tmax), rule, &summary);
  }
  if (p.get<bool>("melting")) {
    if (m.strength.kind == StrengthKind::none)
      throw InputError(base + "melting: true needs a strength model (the melt switch replaces the solid's strength)");
    const auto& ml = p.sublist("Melt");
    MeltParams& mp = m.strength.melt;
    mp.enabled = true;
    mp.Tm0 = ml.get<double>("Tm0");
    mp.p_ref = ml.get<double>("p_ref");
    mp.a = ml.get<double>("a");
    mp.c = ml.get<double>("c");
    mp.law = ml.get<std::string>("viscosity_law") == "constant" ? ViscosityLaw::constant : ViscosityLaw::arrhenius;
    mp.mu_ref = ml.get<double>("mu_ref");
    mp.E_mu = ml.get<double>("activation_energy");
    mp.T_ref = ml.get<double>("T_ref");
  }

  if (p.get<std::string>("chemistry") == "tarver") {
    if (m.thermal.kind != ThermalKind::cp_table)
      throw InputError(base + "chemistry: \"tarver\" needs thermal = hmx_cp_table (the species' heat capacities)");
    const auto& c = p.sublist("Tarver");
    m.reactive = true;
    m.chemistry.atol_Y = c.get<double>("atol_mass_fraction");
    m.chemistry.rtol_T = c.get<double>("rtol_temperature");
    m.chemistry.max_substeps = c.get<int>("max_substeps");
  }
  m.vars = make_layout(dim, m.strength.n_branches, m.reactive);
  if (m.vars.nvar > max_flux_variables)
    throw InputError(base + "Maxwell: " + std::to_string(m.vars.nvar) + " variables per cell exceed the flux kernel's " +
                     std::to_string(max_flux_variables) + " (enable lumping or use fewer branches)");
  if (log_summary) *log_summary = summary;
  return m;
}

}  // namespace pbxshock
