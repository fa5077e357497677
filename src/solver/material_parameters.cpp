// Deck interface of the material: the equation of state and its constants.
#include "core/error.hpp"
#include "run/run_config.hpp"

namespace pbxshock {

ListSpec material_parameters() {
  ListSpec s;
  s.name = "Material";
  s.doc = "The material that fills the domain (one material in this version).";
  s.choice("eos", "ideal_gas", {"ideal_gas", "stiffened_gas"}, "Equation of state: p = (gamma-1) rho e - gamma p_inf.")
      .real("gamma", 1.4, "", "Ratio of specific heats (stiffened gas: the Grueneisen-like exponent; water 4.4).", 1, 100, true)
      .real("p_inf", 0, "Pa", "Stiffening pressure of the stiffened gas (water 6e8); must be 0 for ideal_gas.", 0)
      .real("cv", 718, "J/(kg K)", "Specific heat at constant volume, for the temperature.", 0, 1e9, true);
  return s;
}

EosParams read_material(const Teuchos::ParameterList& p) {
  EosParams e;
  e.kind = p.get<std::string>("eos") == "stiffened_gas" ? EosKind::stiffened_gas : EosKind::ideal_gas;
  e.gamma = p.get<double>("gamma");
  e.p_inf = p.get<double>("p_inf");
  e.cv = p.get<double>("cv");
  if (e.kind == EosKind::ideal_gas && e.p_inf != 0)
    throw InputError("Material/p_inf: " + number_text(e.p_inf) + " given, but an ideal_gas has p_inf = 0 (use eos stiffened_gas)");
  return e;
}

}  // namespace pbxshock
