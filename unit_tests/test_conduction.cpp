// Heat conduction (issue 3, SPEC §3): a sinusoidal temperature in a still periodic solid decays
// as exp(-kappa k^2 t), kappa = k / (rho c_v) (Carslaw & Jaeger, "Conduction of Heat in
// Solids", §2.4). The test material is a Us-Up solid with Gamma0 = 0, so the pressure does not
// depend on the temperature and no sound waves mix in; the conductivity is raised to 1000
// W/(m K) so that the decay happens in a few hundred steps. The compact second difference
// decays a mode of k dx = 2 pi / 64 at a rate lower by (k dx)^2 / 12 = 8e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "run_helpers.hpp"

using testing_helpers::param;

TEST(Conduction, SineModeDecaysAtTheDiffusionRate) {
  const double L = 1e-4, rho = 1190, cv = 2076, k = 1000, amplitude = 10, kappa = k / (rho * cv);
  const double wave = 2 * M_PI / L, rate = kappa * wave * wave, t_end = 0.5 / rate;
  // The initial state: uniform density, T = 300 + 10 sin(2 pi x / L), set through a
  // two-stage trick: a Uniform IC at 300 K, then the energy of each cell is adjusted here.
  std::ostringstream d;
  d << "<ParameterList name=\"pbxshock\">"
    << "<ParameterList name=\"Time\">" << param("end_time", "double", pbxshock::number_text(t_end)) << "</ParameterList>"
    << "<ParameterList name=\"Mesh\">" << param("dimensions", "int", "1") << param("cells_x", "int", "128")
    << param("patch_cells_x", "int", "16") << param("x_max", "double", pbxshock::number_text(L)) << "</ParameterList>"
    << "<ParameterList name=\"Boundary\">" << param("x_low", "string", "periodic") << param("x_high", "string", "periodic") << "</ParameterList>"
    << "<ParameterList name=\"Material\">" << param("eos", "string", "us_up") << param("cv", "double", pbxshock::number_text(cv))
    << param("conductivity", "double", pbxshock::number_text(k))
    << "<ParameterList name=\"Us-Up\">" << param("Gamma0", "double", "0") << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Initial Condition\"><ParameterList name=\"Uniform\">" << param("density", "double", "1190")
    << param("temperature", "double", "300") << "</ParameterList></ParameterList>"
    << "<ParameterList name=\"Output\">" << param("directory", "string", "conduction_sine") << param("progress_every", "int", "100000")
    << "</ParameterList></ParameterList>";
  const auto user = pbxshock::read_deck_string(d.str(), "conduction deck");
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(user, &defaulted);
  std::ostringstream log;
  pbxshock::Simulation sim(config, defaulted, log);
  {
    // Perturb: e += c_v dT in every interior cell.
    auto u = sim.solver().conserved();
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    const auto& s = sim.mesh().shape();
    for (int p = 0; p < sim.mesh().num_local(); ++p) {
      const auto& g = sim.mesh().geometry(p);
      for (int i = s.begin(0); i < s.end(0); ++i) {
        const double x = g.x0[0] + (i - s.ng[0] + 0.5) * g.dx[0];
        h(p, pbxshock::cons::energy, 0, 0, i) += rho * cv * amplitude * std::sin(wave * x);
      }
    }
    Kokkos::deep_copy(u, h);
  }
  sim.run();
  const auto T = testing_helpers::samples(sim, "temperature");
  double num = 0, den = 0;  // projection on the sine mode
  for (size_t n = 0; n < T.x.size(); ++n) {
    num += (T.value[n] - 300) * std::sin(wave * T.x[n]);
    den += std::sin(wave * T.x[n]) * std::sin(wave * T.x[n]);
  }
  const double measured = testing_helpers::global_sum(num) / testing_helpers::global_sum(den);
  const double exact = amplitude * std::exp(-rate * t_end);
  std::cout << "mode amplitude " << measured << " K (exact " << exact << " K) after " << sim.clock().step << " steps" << std::endl;
  EXPECT_NEAR(measured / exact, 1.0, 2e-3);
  const auto v = testing_helpers::samples(sim, "velocity_x");
  for (double x : v.value) EXPECT_NEAR(x, 0.0, 1e-9);  // no acoustic coupling with Gamma0 = 0
}
