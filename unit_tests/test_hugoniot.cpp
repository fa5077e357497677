// Hugoniot verification (issue 3): a piston at Up = 500, 1500, 2500 m/s drives a planar shock
// into HMX (Birch-Murnaghan Mie-Grueneisen) and into Estane (Us-Up Mie-Grueneisen), from the
// shipped decks inputs/verification/hugoniot_*.xml. The shock speed, post-shock pressure and
// density must lie within 0.5 % of the Rankine-Hugoniot state of the same EOS, solved here:
//   rho0 Us = rho1 (Us - Up),  p1 = p0 + rho0 Us Up,  e1 = e0 + (p1 + p0)(V0 - V1)/2
// (Zel'dovich & Raizer, ch. I §15), by bisection on eta = 1 - rho0/rho1 for p(rho1, e1) = p1.
// The shock speed comes from the front positions at t/2 and t, which cancels the start-up
// offset of the front. The material that entered through the piston is checked too.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "run_helpers.hpp"
#include "test_paths.hpp"

using namespace pbxshock;

namespace {

struct ShockState {
  double rho, p, us;
};

ShockState rankine_hugoniot(const EosParams& eos, double rho0, double p0, double up) {
  const double e0 = eos_internal_energy(eos, rho0, p0);
  auto residual = [&](double eta, ShockState& s) {
    s.us = up / eta;
    s.rho = rho0 / (1 - eta);
    s.p = p0 + rho0 * s.us * up;
    const double e1 = e0 + 0.5 * (s.p + p0) * eta / rho0;
    return eos_pressure(eos, s.rho, e1) - s.p;
  };
  double lo = 1e-6, hi = 0.6;  // EOS pressure exceeds the RH pressure at strong compression
  ShockState s{};
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid, s) > 0 ? hi : lo) = mid;
  }
  residual(0.5 * (lo + hi), s);
  return s;
}

struct HugoniotCase {
  const char* deck;
  double up;
  const char* reconstruction = "component";  // Numerics/reconstruction
  // Bound on the plateau's relative pressure wiggle (0: not checked). Component-wise ENO3
  // leaves 3.0e-3 behind the HMX shock at 2500 m/s; characteristic-wise 4.3e-4.
  double max_pressure_wiggle = 0;
};

// The largest relative deviation of a field from its mean over [a, b]: the post-shock
// oscillation that the two reconstructions are compared on (docs/verification.md).
double plateau_wiggle(pbxshock::Simulation& sim, const std::string& name, double a, double b, double mean) {
  const auto s = testing_helpers::samples(sim, name);
  double worst = 0;
  for (size_t n = 0; n < s.x.size(); ++n)
    if (s.x[n] >= a && s.x[n] <= b) worst = std::max(worst, std::fabs(s.value[n] / mean - 1));
  return worst;
}

class Hugoniot : public ::testing::TestWithParam<HugoniotCase> {};

}  // namespace

TEST_P(Hugoniot, ShockMatchesRankineHugoniot) {
  const auto c = GetParam();
  auto deck = testing_helpers::shipped_deck(std::string("inputs/verification/") + c.deck);
  const double rho0 = deck.sublist("Initial Condition").sublist("Uniform").get<double>("density");
  Teuchos::ParameterList defaulted;
  const EosParams eos = read_run_config(deck, &defaulted).material.eos;
  const ShockState rh = rankine_hugoniot(eos, rho0, 0.0, c.up);
  const double length = deck.sublist("Mesh").get<double>("x_max");
  const double t = 0.75 * length / rh.us;  // the front ends at 3/4 of the domain
  deck.sublist("Boundary").set("piston_speed", c.up);
  deck.sublist("Numerics").set("reconstruction", std::string(c.reconstruction));
  std::ostringstream log;
  double front[2];
  std::unique_ptr<Simulation> sim;
  for (int n = 0; n < 2; ++n) {
    const double tn = n == 0 ? 0.5 * t : t;
    deck.sublist("Time").set("end_time", tn);
    deck.sublist("Output").set("directory", testing_helpers::test_output_path(std::string("hugoniot_") + c.deck + "_" +
                                                                             std::to_string(int(c.up)) + "_" + c.reconstruction + "_" + std::to_string(n)));
    sim = testing_helpers::run_deck_list(deck, log);
    front[n] = testing_helpers::front_position(*sim, "density", 0.5 * (rho0 + rh.rho), true);
  }
  const double us = (front[1] - front[0]) / (0.5 * t);
  // The plateau: behind the front by 10 % of its travel, ahead of the material that entered
  // through the piston (x < Up t, which carries the piston's start-up layer).
  const double a = std::max(1.15 * c.up * t, 0.3 * front[1]), b = 0.9 * front[1];
  const double p1 = testing_helpers::mean_over(*sim, "pressure", a, b);
  const double rho1 = testing_helpers::mean_over(*sim, "density", a, b);
  std::cout << c.deck << " " << c.reconstruction << " Up " << c.up << ": Us " << us << " (RH " << rh.us << "), p " << p1 << " (RH " << rh.p
            << "), rho " << rho1 << " (RH " << rh.rho << "); plateau wiggle rho "
            << plateau_wiggle(*sim, "density", a, b, rho1) << ", p " << plateau_wiggle(*sim, "pressure", a, b, p1) << std::endl;
  // Each rank checks the cells it holds, so on several ranks the bound holds on all of them.
  if (c.max_pressure_wiggle > 0) EXPECT_LT(plateau_wiggle(*sim, "pressure", a, b, p1), c.max_pressure_wiggle);
  EXPECT_NEAR(us / rh.us, 1.0, 5e-3);
  EXPECT_NEAR(p1 / rh.p, 1.0, 5e-3);
  EXPECT_NEAR(rho1 / rh.rho, 1.0, 5e-3);
  // The material the piston pushed in (x < Up t) enters in its Rankine-Hugoniot state
  // (Boundary/piston_inflow): its density within 0.2 % (the zero-gradient inflow state put a
  // start-up layer about 2 % too dense there).
  const double entered = testing_helpers::mean_over(*sim, "density", 0.1 * c.up * t, 0.9 * c.up * t);
  std::cout << "  density that entered through the piston: " << entered << " (RH " << rh.rho << ")" << std::endl;
  EXPECT_NEAR(entered / rh.rho, 1.0, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Materials, Hugoniot,
                         ::testing::Values(HugoniotCase{"hugoniot_hmx.xml", 500}, HugoniotCase{"hugoniot_hmx.xml", 1500},
                                           HugoniotCase{"hugoniot_hmx.xml", 2500}, HugoniotCase{"hugoniot_estane.xml", 500},
                                           HugoniotCase{"hugoniot_estane.xml", 1500},
                                           HugoniotCase{"hugoniot_estane.xml", 2500},
                                           HugoniotCase{"hugoniot_hmx.xml", 2500, "characteristic", 1e-3}),
                         [](const auto& info) {
                           return std::string(info.param.deck[9] == 'h' ? "Hmx" : "Estane") + "Up" +
                                  std::to_string(int(info.param.up)) +
                                  (std::string(info.param.reconstruction) == "characteristic" ? "Characteristic" : "");
                         });
