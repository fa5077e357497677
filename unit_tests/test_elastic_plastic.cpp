// Elastic-plastic verification (issue 3): the piston of inputs/verification/ep_piston.xml
// against LANL ExactPack's exact hypoelastic ep_piston solution (an independent code; the file
// unit_tests/data/ep_piston_up100_t1.2us.csv is a copy of shared/data's): elastic precursor at
// 6520.660 m/s, plastic wave at 5505.528 m/s. Wave speeds within 0.5 %; plateau pressure,
// velocity and deviatoric stress within 1 %. Also the J2 radial return point function and
// the plane-strain bookkeeping of the stress constraints.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "material_fixtures.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "stress/stress_update.hpp"

using namespace pbxshock;

namespace {
struct ReferenceProfile {
  std::vector<double> x, rho, p, u, e, sxx;
};
ReferenceProfile read_reference(const std::string& path) {
  std::ifstream in(path);
  ReferenceProfile r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    std::stringstream s(line);
    std::string c;
    double v[6];
    for (int n = 0; n < 6 && std::getline(s, c, ','); ++n) v[n] = std::stod(c);
    r.x.push_back(v[0]); r.rho.push_back(v[1]); r.p.push_back(v[2]); r.u.push_back(v[3]); r.e.push_back(v[4]); r.sxx.push_back(v[5]);
  }
  return r;
}
}  // namespace

TEST(ElasticPlastic, PistonMatchesExactPack) {
  const auto ref = read_reference(std::string(PBX_TEST_DATA_DIR) + "/ep_piston_up100_t1.2us.csv");
  ASSERT_GT(ref.x.size(), 1000u);
  // The reference's three states: plateau at x = 0, precursor just ahead of the plastic wave.
  const double t = 1.2e-6, c_elastic = 6520.660, c_plastic = 5505.528;
  const size_t k_pre = size_t(std::lround(0.0072 / 5e-6));  // x = 7.2 mm: between the waves
  ASSERT_NEAR(ref.x[k_pre], 0.0072, 1e-9);
  auto deck = testing_helpers::shipped_deck("inputs/verification/ep_piston.xml");
  deck.sublist("Output").set("directory", testing_helpers::test_output_path("ep_piston_test"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  ASSERT_NEAR(sim->clock().time, t, 1e-15);
  // Fronts: the velocity crosses half of each jump (precursor 0 -> 29.57, plastic 29.57 -> 100).
  const double u_pre = ref.u[k_pre], u_plateau = ref.u[0];
  const double x_elastic = testing_helpers::front_position(*sim, "velocity_x", 0.5 * u_pre, true);
  const double x_plastic = testing_helpers::front_position(*sim, "velocity_x", 0.5 * (u_pre + u_plateau), true);
  std::cout << "elastic front " << x_elastic / t << " m/s (exact " << c_elastic << "), plastic front " << x_plastic / t
            << " m/s (exact " << c_plastic << ")" << std::endl;
  EXPECT_NEAR(x_elastic / t / c_elastic, 1.0, 5e-3);
  EXPECT_NEAR(x_plastic / t / c_plastic, 1.0, 5e-3);
  // Plateau behind the plastic wave, away from the piston's start-up layer (x < Up t = 0.12 mm).
  const double a = 1.0e-3, b = 0.9 * x_plastic;
  const double p = testing_helpers::mean_over(*sim, "pressure", a, b);
  const double u = testing_helpers::mean_over(*sim, "velocity_x", a, b);
  const double sxx = testing_helpers::mean_over(*sim, "stress_dev_xx", a, b);
  std::cout << "plateau p " << p << " (exact " << ref.p[0] << "), u " << u << " (" << ref.u[0] << "), S_xx " << sxx
            << " (" << ref.sxx[0] << ")" << std::endl;
  EXPECT_NEAR(p / ref.p[0], 1.0, 1e-2);
  EXPECT_NEAR(u / ref.u[0], 1.0, 1e-2);
  EXPECT_NEAR(sxx / ref.sxx[0], 1.0, 1e-2);
  // The precursor state (elastic, at the yield surface).
  const double pa = x_plastic + 0.15 * (x_elastic - x_plastic), pb = x_elastic - 0.15 * (x_elastic - x_plastic);
  const double p_pre = testing_helpers::mean_over(*sim, "pressure", pa, pb);
  const double u_pre_run = testing_helpers::mean_over(*sim, "velocity_x", pa, pb);
  const double s_pre = testing_helpers::mean_over(*sim, "stress_dev_xx", pa, pb);
  std::cout << "precursor p " << p_pre << " (exact " << ref.p[k_pre] << "), u " << u_pre_run << " (" << u_pre << "), S_xx "
            << s_pre << " (" << ref.sxx[k_pre] << ")" << std::endl;
  EXPECT_NEAR(p_pre / ref.p[k_pre], 1.0, 1e-2);
  EXPECT_NEAR(u_pre_run / u_pre, 1.0, 1e-2);
  EXPECT_NEAR(s_pre / ref.sxx[k_pre], 1.0, 1e-2);
}

TEST(ElasticPlastic, RadialReturnPointFunction) {
  // Pure shear S_xy = tau in plane strain: sqrt(3/2 S:S) = sqrt(3/2 * 2 tau^2) = sqrt(3) tau.
  const double yield = 260e6;
  Real S[4] = {0, 0, 0, 200e6};
  const double f = radial_return_factor(S, 4, yield);
  EXPECT_NEAR(f, yield / (std::sqrt(3.0) * 200e6), 1e-14);
  for (auto& s : S) s *= f;
  EXPECT_NEAR(std::sqrt(1.5 * stress_contraction(S, 4)), yield, 1e-6);  // on the yield surface
  // Uniaxial-strain deviator (2, -1, -1) s: sqrt(3/2 * 6 s^2) = 3 s. Elastic below the surface.
  Real E[4] = {2 * 80e6, -80e6, -80e6, 0};
  EXPECT_EQ(radial_return_factor(E, 4, yield), 1.0);  // 240 MPa < 260 MPa: untouched
  Real P[6] = {2 * 100e6, -100e6, -100e6, 0, 0, 0};
  EXPECT_NEAR(radial_return_factor(P, 6, yield), 260.0 / 300.0, 1e-14);
}

TEST(ElasticPlastic, StressConstraintsKeepPlaneStrainAndYield) {
  const MaterialModel m = testing_helpers::hmx_elastic_plastic();  // sigma_Y = 260 MPa
  const double rho = 1900;
  // Trial deviator with a trace error (S_zz inconsistent) and beyond yield.
  Real q[9] = {rho, 0, 0, 0, rho * 1e6, rho * 300e6, rho * -100e6, rho * 7e6, rho * 50e6};
  const double E = q[4];
  constrain_cell_stress(m, q);
  const Real S[4] = {q[5] / rho, q[6] / rho, q[7] / rho, q[8] / rho};
  EXPECT_NEAR(S[0] + S[1] + S[2], 0.0, 1e-6);                              // S_zz = -(S_xx + S_yy)
  EXPECT_NEAR(std::sqrt(1.5 * stress_contraction(S, 4)), 260e6, 1e-3);      // returned to the surface
  EXPECT_NEAR(S[0] / S[1], -3.0, 1e-12);                                    // radial: ratios kept
  EXPECT_EQ(q[4], E);  // total energy untouched: the plastic work stays as heat
  // An elastic state only gets its trace fixed.
  Real r[9] = {rho, 0, 0, 0, rho * 1e6, rho * 50e6, rho * -20e6, 0, rho * 10e6};
  constrain_cell_stress(m, r);
  EXPECT_DOUBLE_EQ(r[5], rho * 50e6);
  EXPECT_DOUBLE_EQ(r[8], rho * 10e6);
  EXPECT_DOUBLE_EQ(r[7], -(r[5] + r[6]));
}
