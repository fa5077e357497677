// The generalized-Maxwell (Prony) spectrum of a material and its lumping (SPEC §2.2).
#pragma once
#include <string>
#include <vector>

#include "strength/strength_model.hpp"

namespace pbxshock {

struct MaxwellBranch {
  double G;    // Pa
  double tau;  // s; infinity for the rubbery branch
};

// The box spectrum: n branches of (G_glassy - G_rubbery)/n each, tau log-spaced from tau_min to
// tau_max, plus the rubbery G_0 branch (tau = infinity), listed first.
std::vector<MaxwellBranch> box_spectrum(int n, double G_glassy, double G_rubbery, double tau_min, double tau_max);

struct LumpingRule {
  bool enabled = true;
  double elastic_above = 0;  // s: branches with tau above join the elastic branch
  double viscous_below = 0;  // s: branches with tau below become a viscosity G tau
};

// The strength model of the branches after lumping: one elastic branch (the rubbery one plus
// every slow branch), the kept branches, and the viscosity of the fast ones. `summary` says
// what was lumped, for the run log.
StrengthParams lump_spectrum(const std::vector<MaxwellBranch>& branches, const LumpingRule& rule, std::string* summary);

}  // namespace pbxshock
