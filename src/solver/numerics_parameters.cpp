// Deck interface of the numerical scheme's constants.
#include "run/run_config.hpp"

namespace pbxshock {

ListSpec numerics_parameters() {
  ListSpec s;
  s.name = "Numerics";
  s.doc = "Constants of the ENO3 / local Lax-Friedrichs / TVD-RK3 scheme.";
  s.real("eno3_bias", 2.0, "",
         "Bias of the ENO3 stencil choice toward the upwind-centred stencil (Shu 1990); 1 is classical ENO, "
         "which loses accuracy at smooth inflection points (docs/numerics.md).",
         1.0, 100.0);
  return s;
}

SchemeParams read_numerics(const Teuchos::ParameterList& p) {
  SchemeParams s;
  s.eno3_bias = p.get<double>("eno3_bias");
  return s;
}

}  // namespace pbxshock
