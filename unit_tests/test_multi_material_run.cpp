// Runs of decks with several materials (issue 9, item 4): the user's path through the ghost-
// fluid solver. The initial composite fields and material ids follow the Geometry; the
// history's per-material masses add up to the total and drift within a stated bound; field
// dumps hold the composite and per-material fields and every levelset; probes sample the
// composite fields; a restart continues bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "input/deck_overrides.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "three_phase_deck.hpp"

using testing_helpers::test_output_path;

namespace {

// The value of a dumped dataset (any field a dump writes: composite, levelset, per-material)
// at the cell whose centre is nearest (x, y), from this rank's cells (NaN when another rank
// holds it).
double at(pbxshock::Simulation& sim, const std::string& name, double x, double y) {
  for (const auto& f : sim.model().compute_output_fields()) {
    if (f.name != name) continue;
    auto h = Kokkos::create_mirror(Kokkos::HostSpace(), f.pack);
    Kokkos::deep_copy(h, f.pack);
    const auto& s = sim.mesh().shape();
    for (int p = 0; p < sim.mesh().num_local(); ++p) {
      const auto& g = sim.mesh().geometry(p);
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const double cx = g.x0[0] + (i - s.ng[0] + 0.5) * g.dx[0], cy = g.x0[1] + (j - s.ng[1] + 0.5) * g.dx[1];
          if (std::hypot(cx - x, cy - y) < 1e-3 * g.dx[0]) return h(p, f.var, 0, j, i);
        }
    }
    return std::nan("");
  }
  throw std::runtime_error("no dataset " + name);
}

bool has_dataset(const std::string& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool yes = H5Lexists(f, ("/fields/" + name).c_str(), H5P_DEFAULT) > 0;
  H5Fclose(f);
  return yes;
}

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

}  // namespace

TEST(MultiMaterialRun, InitialFieldsFollowTheGeometry) {
  std::ostringstream log;
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(testing_helpers::three_phase_deck("multi_initial").list(), &defaulted);
  auto sim = std::make_unique<pbxshock::Simulation>(config, defaulted, log);  // the initial state, no step
  // Cell centres exactly (3.125 um cells): in the crystal, in the binder, at the pore's centre.
  const struct { double x, y, material, density; } cells[] = {
      {20.3125e-6, 10.9375e-6, 1, 1900}, {51.5625e-6, 79.6875e-6, 2, 1190}, {48.4375e-6, 23.4375e-6, 3, 1.2}};
  for (const auto& c : cells) {
    const double id = at(*sim, "material", c.x, c.y);
    if (std::isnan(id)) continue;  // on another rank
    EXPECT_EQ(id, c.material) << c.x << ", " << c.y;
    EXPECT_EQ(at(*sim, "density", c.x, c.y), c.density) << c.x << ", " << c.y;
  }
  // The crystal's levelset is the signed distance to y = 50 um next to the surface (away from
  // the pore), after the initial reinitialization: within 0.05 cell (issue 9's bound for it).
  const double phi = at(*sim, "levelset_hmx", 85.9375e-6, 48.4375e-6);
  if (!std::isnan(phi)) EXPECT_NEAR(phi, 1.5625e-6, 0.05 * 3.125e-6);
  const double below_binder = at(*sim, "levelset_estane", 85.9375e-6, 48.4375e-6);
  if (!std::isnan(below_binder)) EXPECT_NEAR(below_binder, -1.5625e-6, 0.05 * 3.125e-6);
}

TEST(MultiMaterialRun, OutputsHoldEveryMaterialAndTheMassesAddUp) {
  std::ostringstream log;
  const auto deck = testing_helpers::three_phase_deck("multi_outputs")
                        .set("Time/max_steps", 30)
                        .set("Probes/column/start_x", 50e-6)
                        .set("Probes/column/end_x", 50e-6)
                        .set("Probes/column/start_y", 0.0)
                        .set("Probes/column/end_y", 1e-4)
                        .set("Probes/column/points", 32)
                        .set("Probes/column/every", 10);
  auto sim = testing_helpers::run_deck(deck, log);
  ASSERT_EQ(sim->clock().step, 30);
  const std::string dir = test_output_path("multi_outputs");
  if (rank() == 0) {
    const std::string fields = dir + "/fields_000001.h5";
    for (const char* name : {"density", "pressure", "temperature", "velocity_x", "velocity_y", "von_mises_stress",
                             "material", "levelset_hmx", "levelset_estane", "levelset_gas", "hmx_pressure",
                             "estane_von_mises_stress", "gas_density", "mass_fraction_final_gases", "debonded"})
      EXPECT_TRUE(has_dataset(fields, name)) << name;
    EXPECT_FALSE(has_dataset(fields, "hmx_velocity_z"));  // zero in 2D, not written
    // The probe samples the composite fields and the material id along x = 50 um.
    std::ifstream probe(dir + "/probe_column.csv");
    std::string header;
    std::getline(probe, header);
    EXPECT_NE(header.find(",density,"), std::string::npos) << header;
    EXPECT_NE(header.find(",material"), std::string::npos) << header;
    const auto rows = testing_helpers::csv_rows(dir + "/probe_column.csv");
    ASSERT_EQ(rows.size(), 4u * 32u);  // steps 0, 10, 20, 30
    // Column of the material id: the last. Bottom point in HMX, top in Estane, one in the pore.
    int in_pore = 0;
    for (int n = 0; n < 32; ++n) in_pore += rows[n].back() == 3;
    EXPECT_EQ(rows[0].back(), 1);
    EXPECT_EQ(rows[31].back(), 2);
    EXPECT_GE(in_pore, 5);
  }
  // history.csv: mass is the sum of the materials' masses, and each material's drift stays
  // within one cell of its density along its interfaces (the ghost-fluid method does not
  // conserve; its error is the mass of cells the interface misplaces, at most about one per
  // interface cell): HMX meets 100 um of surface and the 62.8 um pore, so its bound is
  // 1900 kg/m^3 x 3.125 um x 162.8 um per unit depth (11 % of its mass on this coarse mesh),
  // Estane's 1190 x 3.125 um x 100 um, the gas's 1.2 x 3.125 um x 62.8 um.
  const auto rows = testing_helpers::csv_rows(dir + "/history.csv");
  std::ifstream history(dir + "/history.csv");
  std::string header;
  std::getline(history, header);
  EXPECT_NE(header.find("final_gas_mass,max_temperature,mass_hmx,mass_estane,mass_gas,debonded_length"), std::string::npos)
      << header;
  ASSERT_EQ(rows.size(), 31u);
  const double dx = 3.125e-6;
  const double bound[3] = {1900 * dx * 162.8e-6, 1190 * dx * 100e-6, 1.2 * dx * 62.8e-6};
  for (int m = 0; m < 3 && rank() == 0; ++m)
    std::printf("[ measured ] material %d: mass drift %.3e of bound %.3e (%.3f %% of its mass)\n", m,
                rows.back()[10 + m] - rows[0][10 + m], bound[m], 100 * (rows.back()[10 + m] / rows[0][10 + m] - 1));
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 14u);
    // The binder strikes the crystal: a compression, which debonds nothing.
    EXPECT_EQ(r[13], 0) << "step " << r[0];
    EXPECT_NEAR(r[3], r[10] + r[11] + r[12], 1e-12 * r[3]) << "step " << r[0];
    for (int m = 0; m < 3; ++m) EXPECT_LT(std::fabs(r[10 + m] - rows[0][10 + m]), bound[m]) << "material " << m << " step " << r[0];
  }
  // The binder has struck the crystal, so these checks see a flow that did something: the
  // crystal started at 0 Pa, and its first cells are on the way to the 0.8 GPa of the impedance
  // match of 500 m/s (0.3 ns in, the Maxwell branches' 1e-11 s bounding dt, the shock has not
  // crossed one 3.125 um cell yet; 0.27 GPa measured).
  const auto pressure = testing_helpers::samples(*sim, "pressure"), material = testing_helpers::samples(*sim, "material");
  double hmx_peak = 0;
  for (size_t n = 0; n < pressure.value.size(); ++n)
    if (material.value[n] == 1) hmx_peak = std::max(hmx_peak, pressure.value[n]);
  EXPECT_GT(testing_helpers::global_max(hmx_peak), 1e8);
}

TEST(MultiMaterialRun, RestartContinuesBitForBit) {
  std::ostringstream log;
  const auto deck = testing_helpers::three_phase_deck("multi_restart").set("Time/max_steps", 24).set("Output/checkpoint_every", 12);
  auto full = testing_helpers::run_deck(deck, log);
  ASSERT_EQ(full->clock().step, 24);
  const auto reference = testing_helpers::checkpoint_state(*full);
  // 12 is not a multiple of the reinitialization interval (5): the schedule must carry over.
  auto resumed = testing_helpers::run_deck(
      testing_helpers::three_phase_deck("multi_restart")
          .set("Time/max_steps", 24)
          .set("Output/checkpoint_every", 12)
          .set("Output/restart_from", test_output_path("multi_restart/checkpoint_000012.h5")),
      log);
  EXPECT_EQ(resumed->clock().step, 24);
  EXPECT_EQ(resumed->clock().time, full->clock().time);
  const auto again = testing_helpers::checkpoint_state(*resumed);
  ASSERT_EQ(again.size(), reference.size());
  long differ = 0;
  for (size_t n = 0; n < again.size(); ++n) differ += !(again[n] == reference[n]);
  EXPECT_EQ(differ, 0) << "values differing after restart, of " << again.size();
}

TEST(MultiMaterialRun, ShippedCornerDeckRunsOnACoarseMesh) {
  // inputs/paper/corner.xml as shipped but 5 times coarser (2 um cells) and to 1 ns: it reads,
  // sets HMX below and Estane above with the notch in the binder, and runs with its probe.
  auto deck = testing_helpers::shipped_deck("inputs/paper/corner.xml");
  const pbxshock::ListSpec schema = pbxshock::deck_schema();
  for (const std::string s : {"Mesh/cells_x=100", "Mesh/cells_y=60", "Mesh/patch_cells_x=10", "Mesh/patch_cells_y=10",
                              "Time/end_time=1e-9", "Output/plots=false", "Output/field_interval=0",
                              "Output/checkpoint_every=0", "Probes/centreline/points=60"})
    pbxshock::apply_override(deck, schema, s);
  deck.sublist("Output").set("directory", test_output_path("corner_coarse"));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  EXPECT_EQ(sim->clock().time, 1e-9);
  // Centres of 2 um cells: crystal below the notch, binder above, binder inside the notch.
  const struct { double x, y, material; } cells[] = {{101e-6, 21e-6, 1}, {101e-6, 101e-6, 2}, {101e-6, 61e-6, 2},
                                                     {81e-6, 61e-6, 1}};
  for (const auto& c : cells) {
    const double id = at(*sim, "material", c.x, c.y);
    if (!std::isnan(id)) EXPECT_EQ(id, c.material) << c.x << ", " << c.y;
  }
  if (rank() == 0) {
    const auto rows = testing_helpers::csv_rows(test_output_path("corner_coarse/probe_centreline.csv"));
    EXPECT_GT(rows.size(), 60u);
  }
}
