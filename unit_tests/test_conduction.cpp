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

TEST(Conduction, SineModeDecaysAtTheDiffusionRate) {
  const double L = 1e-4, rho = 1190, cv = 2076, k = 1000, amplitude = 10, kappa = k / (rho * cv);
  const double wave = 2 * M_PI / L, rate = kappa * wave * wave, t_end = 0.5 / rate;
  // The initial state: uniform density, T = 300 + 10 sin(2 pi x / L), set through a
  // two-stage trick: a Uniform IC at 300 K, then the energy of each cell is adjusted here.
  const auto deck = testing_helpers::small_deck("conduction_sine")
                        .set("Time/end_time", t_end)
                        .set("Mesh/dimensions", 1)
                        .set("Mesh/cells_x", 128)
                        .erase("Mesh/cells_y")
                        .set("Mesh/patch_cells_x", 16)
                        .set("Mesh/x_max", L)
                        .set("Boundary/x_low", "periodic")
                        .set("Boundary/x_high", "periodic")
                        .set("Material/eos", "us_up")
                        .set("Material/cv", cv)
                        .set("Material/conductivity", k)
                        .set("Material/Us-Up/Gamma0", 0.0)
                        .set("Initial Condition/Uniform/density", 1190.0)
                        .set("Initial Condition/Uniform/temperature", 300.0);
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(deck.list(), &defaulted);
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
        const double x = g.centre(0, i - s.ng[0]);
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
