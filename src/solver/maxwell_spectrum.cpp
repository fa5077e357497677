// Box spectrum and branch lumping. A branch whose tau is far above the run's end time does not
// relax during the run: adding its G to the elastic branch changes nothing the run can see. A
// branch whose tau is far below the time step is always relaxed: its stress is 2 G tau D^d, a
// viscosity G tau. Both limits are exact in their asymptotes; a test compares lumped and full
// models on a shock run (unit_tests/test_viscoelastic.cpp).
#include "solver/maxwell_spectrum.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace pbxshock {

std::vector<MaxwellBranch> box_spectrum(int n, double G_glassy, double G_rubbery, double tau_min, double tau_max) {
  std::vector<MaxwellBranch> b;
  b.push_back({G_rubbery, std::numeric_limits<double>::infinity()});
  const double lo = std::log10(tau_min), hi = std::log10(tau_max);
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    b.push_back({(G_glassy - G_rubbery) / n, std::pow(10.0, t)});
  }
  return b;
}

StrengthParams lump_spectrum(const std::vector<MaxwellBranch>& branches, const LumpingRule& rule, std::string* summary) {
  StrengthParams s;
  s.kind = StrengthKind::maxwell;
  double elastic_G = 0;
  int n_elastic = 0, n_viscous = 0;
  std::vector<MaxwellBranch> kept;
  for (const auto& b : branches) {
    if (std::isinf(b.tau) || (rule.enabled && b.tau > rule.elastic_above)) {
      elastic_G += b.G;
      ++n_elastic;
    } else if (rule.enabled && b.tau < rule.viscous_below) {
      s.viscosity += b.G * b.tau;
      ++n_viscous;
    } else {
      kept.push_back(b);
    }
  }
  const int n_total = int(kept.size()) + (n_elastic > 0 ? 1 : 0);
  if (n_total > max_branches)
    throw InputError("Material/Maxwell: " + std::to_string(n_total) + " transported branches, at most " +
                     std::to_string(max_branches) + " (enable lumping or use fewer branches)");
  if (n_elastic > 0) {
    s.G[s.n_branches] = elastic_G;
    s.inv_tau[s.n_branches++] = 0;
  }
  for (const auto& b : kept) {
    s.G[s.n_branches] = b.G;
    s.inv_tau[s.n_branches++] = 1.0 / b.tau;
  }
  if (summary) {
    std::ostringstream o;
    o << branches.size() << " Maxwell branches: " << n_elastic << " elastic (G = " << elastic_G << " Pa), "
      << kept.size() << " transported, " << n_viscous << " viscous (eta = " << s.viscosity << " Pa s)";
    *summary = o.str();
  }
  return s;
}

}  // namespace pbxshock
