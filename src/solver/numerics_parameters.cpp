// Deck interface of the numerical scheme's constants.
#include "solver/numerics_parameters.hpp"

namespace pbxshock {

ListSpec numerics_parameters() {
  ListSpec s;
  s.name = "Numerics";
  s.doc = "Constants of the ENO3 / local Lax-Friedrichs / TVD-RK3 scheme.";
  s.real("eno3_bias", 2.0, "",
         "Bias of the ENO3 stencil choice toward the upwind-centred stencil (Shu 1990); 1 is classical ENO, "
         "which loses accuracy at smooth inflection points (docs/numerics.md).",
         1.0, 100.0);
  s.flag("positivity_limiter", true,
         "Positivity-preserving flux limiter (Hu, Adams & Shu 2013): blends a face flux toward first-order LLF only "
         "where a cell would otherwise leave the EOS's admissible set (density or c^2 not positive); smooth and "
         "mildly shocked flows are unchanged bit for bit (docs/numerics.md).");
  s.choice("reconstruction", "component", {"component", "characteristic"},
           "Variables ENO3 reconstructs: 'component' works on the conserved variables one by one; 'characteristic' "
           "projects rho, rho u, E on the eigenvectors of each face's mean state (general EOS) and leaves stresses "
           "component-wise. Either way the species fluxes are the mass flux times upwind mass fractions "
           "(docs/numerics.md). Measured comparison in docs/verification.md.");
  return s;
}

SchemeParams read_numerics(const Teuchos::ParameterList& p) {
  SchemeParams s;
  s.eno3_bias = p.get<double>("eno3_bias");
  s.positivity_limiter = p.get<bool>("positivity_limiter");
  s.characteristic = p.get<std::string>("reconstruction") == "characteristic";
  return s;
}

}  // namespace pbxshock
