// Runs of decks with several materials (issue 9, item 4): the user's path through the ghost-
// fluid solver. The initial composite fields and material ids follow the Geometry; the
// history's per-material masses add up to the total and drift within a stated bound; field
// dumps hold the composite and per-material fields and every levelset; probes sample the
// composite fields; a restart continues bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "input/deck_overrides.hpp"
#include "run/multi_material_run.hpp"
#include "run_helpers.hpp"
#include "sanitizer_skip.hpp"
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
          const double cx = g.centre(0, i - s.ng[0]), cy = g.centre(1, j - s.ng[1]);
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
  EXPECT_NE(header.find("final_gas_mass,max_temperature,mass_hmx,mass_estane,mass_gas,debonded_length,void_volume"),
            std::string::npos)
      << header;
  ASSERT_EQ(rows.size(), 31u);
  const double dx = 3.125e-6;
  const double bound[3] = {1900 * dx * 162.8e-6, 1190 * dx * 100e-6, 1.2 * dx * 62.8e-6};
  for (int m = 0; m < 3 && rank() == 0; ++m)
    std::printf("[ measured ] material %d: mass drift %.3e of bound %.3e (%.3f %% of its mass)\n", m,
                rows.back()[10 + m] - rows[0][10 + m], bound[m], 100 * (rows.back()[10 + m] / rows[0][10 + m] - 1));
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 15u);
    // The binder strikes the crystal: a compression, which debonds nothing. The gas fills the
    // pore: no void, but for where the levelsets of touching materials are not exactly each
    // other's negative (the advection and reinitialization of each on its own): at most a
    // tenth of one cell (1.6e-13 m^2, 1.7 % of a cell, measured).
    EXPECT_EQ(r[13], 0) << "step " << r[0];
    EXPECT_LT(r[14], 0.1 * dx * dx) << "step " << r[0];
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

// The void and hotspot columns against areas known exactly: a pore of void (radius 10 um, so
// pi r^2 = 314.16 um^2) in HMX at 298.15 K filling a 100 um square. Tolerance 1 %: the
// sub-cell ramp of void_volume is exact for a plane and errs by the circle's curvature over
// the 3.125 um cells (0.24 % measured). Below the initial temperature every material cell is
// "hot"; above it none is. The same columns of a one-material run: the whole domain, or none.
TEST(MultiMaterialRun, VoidAndHotspotVolumesMeasureTheirAreas) {
  std::ostringstream log;
  auto d = testing_helpers::small_deck("multi_void_volume");
  d.set("Mesh/x_max", 1e-4).set("Mesh/y_max", 1e-4).set("Time/max_steps", 1);
  d.set("Geometry/pore/type", "circle").set("Geometry/pore/x", 5e-5).set("Geometry/pore/y", 5e-5).set("Geometry/pore/radius", 1e-5);
  d.set("Geometry/box/type", "rectangle").set("Geometry/box/x_low", -1.0).set("Geometry/box/y_low", -1.0)
      .set("Geometry/box/x_high", 1.0).set("Geometry/box/y_high", 1.0);
  d.set("Geometry/crystal/type", "difference").set("Geometry/crystal/of", "box, pore");
  d.set("Materials/hmx/region", "crystal")
      .set("Materials/hmx/eos", "hmx_birch_murnaghan")
      .set("Materials/hmx/thermal", "hmx_cp_table")
      .set("Materials/hmx/Initial Condition/Uniform/density", 1900.0)
      .set("Materials/hmx/Initial Condition/Uniform/pressure", 0.0);
  d.set("Output/hotspot_temperatures", "200, 5000");
  auto sim = testing_helpers::run_deck(d, log);
  std::ifstream history(test_output_path("multi_void_volume/history.csv"));
  std::string header;
  std::getline(history, header);
  EXPECT_NE(header.find("debonded_length,void_volume,hotspot_volume_200K,hotspot_volume_5000K"), std::string::npos) << header;
  const auto rows = testing_helpers::csv_rows(test_output_path("multi_void_volume/history.csv"));
  ASSERT_FALSE(rows.empty());
  const auto& r = rows[0];
  ASSERT_EQ(r.size(), 15u);
  const double pore = M_PI * 1e-10, box = 1e-8;
  if (rank() == 0) std::printf("[ measured ] void %.6e m^2 (exact %.6e), hot above 200 K %.6e\n", r[12], pore, r[13]);
  EXPECT_NEAR(r[12], pore, 0.01 * pore);
  EXPECT_NEAR(r[13], box - pore, 0.01 * pore);  // every HMX cell: its cells are those outside the pore
  EXPECT_EQ(r[14], 0);

  auto one = testing_helpers::small_deck("single_hotspot_volume").set("Time/max_steps", 1);
  one.set("Mesh/x_max", 2.0).set("Output/hotspot_temperatures", "1e-3, 1e9");
  auto single = testing_helpers::run_deck(one, log);
  const auto single_rows = testing_helpers::csv_rows(test_output_path("single_hotspot_volume/history.csv"));
  ASSERT_FALSE(single_rows.empty());
  ASSERT_EQ(single_rows[0].size(), 12u);
  EXPECT_NEAR(single_rows[0][10], 2.0, 1e-12);  // the 2 m x 1 m domain
  EXPECT_EQ(single_rows[0][11], 0);
}

namespace {
// The three-phase deck to 24 steps, then again restarted from its checkpoint of step 12: every
// checkpointed value bit for bit, the reinitialization's clock, and the end-of-run line's count
// of reinitializations. Returns the travel the checkpoint carried.
double expect_restart_bit_for_bit(const std::string& name, int reinit_interval) {
  const auto deck = [&] {
    return testing_helpers::three_phase_deck(name)
        .set("Time/max_steps", 24)
        .set("Output/checkpoint_every", 12)
        .set("Levelsets/reinit_interval", reinit_interval);
  };
  std::ostringstream full_log;
  auto full = testing_helpers::run_deck(deck(), full_log);
  EXPECT_EQ(full->clock().step, 24);
  const auto reference = testing_helpers::checkpoint_state(*full);
  // The end-of-run line counts the steps' reinitializations: at interval 5, after steps 5, 10,
  // 15 and 20; the travel (0.04 cells by step 24) forces none.
  const std::string expected_count = reinit_interval == 5 ? "levelsets reinitialized 4 times, 0 forced by the interfaces' travel"
                                                          : "levelsets reinitialized 0 times, 0 forced by the interfaces' travel";
  if (rank() == 0) EXPECT_NE(full_log.str().find(expected_count), std::string::npos) << full_log.str();
  pbxshock::RunClock full_clock;
  full->model().record_model_clock(full_clock);
  const auto expect_resumed_equal = [&](const std::string& checkpoint, const std::string& what) {
    std::ostringstream resumed_log;
    auto resumed = testing_helpers::run_deck(deck().set("Output/restart_from", checkpoint), resumed_log);
    EXPECT_EQ(resumed->clock().step, 24) << what;
    // Counted by this invocation: after steps 15 and 20 at interval 5.
    const std::string resumed_count = reinit_interval == 5 ? "levelsets reinitialized 2 times" : "levelsets reinitialized 0 times";
    if (rank() == 0) EXPECT_NE(resumed_log.str().find(resumed_count), std::string::npos) << what << ": " << resumed_log.str();
    EXPECT_EQ(resumed->clock().time, full->clock().time) << what;
    const auto again = testing_helpers::checkpoint_state(*resumed);
    EXPECT_EQ(again.size(), reference.size()) << what;
    long differ = 0;
    for (size_t n = 0; n < std::min(again.size(), reference.size()); ++n) differ += !(again[n] == reference[n]);
    EXPECT_EQ(differ, 0) << "values differing after restart, of " << again.size() << " (reinit_interval "
                         << reinit_interval << ", " << what << ")";
    // The reinitialization's clock goes on from the checkpoint's: a restart that started the
    // travel again from 0 would be short by the travel before step 12, and one that started
    // the steps since the last reinitialization from 0 would reinitialize late.
    pbxshock::RunClock resumed_clock;
    resumed->model().record_model_clock(resumed_clock);
    EXPECT_EQ(resumed_clock.interface_travel, full_clock.interface_travel) << what;
    EXPECT_EQ(resumed_clock.steps_since_reinitialization, full_clock.steps_since_reinitialization) << what;
  };
  const std::string checkpoint = test_output_path(name + "/checkpoint_000012.h5");
  expect_resumed_equal(checkpoint, "this format");
  // A checkpoint as written before it kept the steps since the last reinitialization: the
  // restart counts them from a schedule that started at step 0, which is this run's (the
  // travel forced no reinitialization before step 12 at interval 5; without a schedule the
  // count is not used).
  const std::string older = test_output_path(name + "/older_format_000012.h5");
  if (rank() == 0) {
    std::filesystem::copy_file(checkpoint, older, std::filesystem::copy_options::overwrite_existing);
    const hid_t f = H5Fopen(older.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(f, 0);
    EXPECT_GE(H5Adelete(f, "steps_since_reinitialization"), 0);
    H5Fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  expect_resumed_equal(older, "a checkpoint without steps_since_reinitialization");
  // The checkpoint's root attributes (no fields asked for).
  return pbxshock::read_patch_file(checkpoint, full->mesh(), {}).at("interface_travel");
}
}  // namespace

TEST(MultiMaterialRun, RestartContinuesBitForBit) {
  // 12 is not a multiple of the reinitialization interval (5): the schedule must carry over.
  expect_restart_bit_for_bit("multi_restart", 5);
  // Without a schedule the levelsets are reinitialized when the interfaces have travelled half
  // a cell (GhostFluidSolver::step): the travel at step 12 must carry over, and it is not 0
  // there (else this case would not test it).
  const double travel = expect_restart_bit_for_bit("multi_restart_travel", 0);
  std::printf("interfaces' travel carried by the checkpoint of step 12: %.4f cells\n", travel);
  EXPECT_GT(travel, 0.0);
}

namespace {
// A shipped deck with `overrides`, to 1 ns without plots, field dumps or checkpoints, writing
// under test output `out`; the run must reach 1 ns.
std::unique_ptr<pbxshock::Simulation> run_shipped_deck(const std::string& path, const std::string& out,
                                                       const std::vector<std::string>& overrides) {
  auto deck = testing_helpers::shipped_deck(path);
  const pbxshock::ListSpec schema = pbxshock::deck_schema();
  std::vector<std::string> all = {"Time/end_time=1e-9", "Output/plots=false", "Output/field_interval=0",
                                  "Output/checkpoint_every=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  for (const std::string& s : all) pbxshock::apply_override(deck, schema, s);
  deck.sublist("Output").set("directory", test_output_path(out));
  std::ostringstream log;
  auto sim = testing_helpers::run_deck_list(deck, log);
  EXPECT_EQ(sim->clock().time, 1e-9);
  return sim;
}
}  // namespace

TEST(MultiMaterialRun, ShippedCornerDeckRunsOnACoarseMesh) {
  // inputs/paper/corner.xml as shipped but 5 times coarser (2 um cells) and to 1 ns: it reads,
  // sets HMX below and Estane above with the notch in the binder, and runs with its probe.
  auto sim = run_shipped_deck("inputs/paper/corner.xml", "corner_coarse",
                              {"Mesh/cells_x=100", "Mesh/cells_y=60", "Mesh/patch_cells_x=10", "Mesh/patch_cells_y=10",
                               "Probes/centreline/points=60"});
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

namespace {
// Every dumped dataset of a uniform 2D mesh on the global grid of its cells, (dataset, j, i)
// flattened, gathered from every rank (each cell is written by the one rank holding it, the
// others add zeros).
std::vector<double> global_datasets(pbxshock::Simulation& sim, int nx, int ny) {
  const auto fields = sim.model().compute_output_fields();
  std::vector<double> local(fields.size() * nx * ny, 0.0), global(local.size());
  const auto& s = sim.mesh().shape();
  for (size_t n = 0; n < fields.size(); ++n) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fields[n].pack);
    for (int p = 0; p < sim.mesh().num_local(); ++p) {
      const auto& g = sim.mesh().geometry(p);
      for (int j = 0; j < s.n[1]; ++j)
        for (int i = 0; i < s.n[0]; ++i) {
          const long gi = long(g.first_cell[0]) + i, gj = long(g.first_cell[1]) + j;
          local[(n * ny + gj) * nx + gi] = h(p, fields[n].var, 0, j + s.ng[1], i + s.ng[0]);
        }
    }
  }
  MPI_Allreduce(local.data(), global.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return global;
}
}  // namespace

// How the mesh is cut into patches must not change a result. The corner deck's 45-degree notch
// walls pass exactly through a diagonal of cell centres (apex on a cell corner), where each
// levelset is 0 up to round-off: with centres placed from each patch's rounded lower corner,
// patches of 10 x 10 and 20 x 12 put cells there in different materials (on the deck's 0.625
// um mesh, 21 cells; the runs' hottest binder cells then differed by 5 % at 15 ns). Centres
// from global cell indices (core/cell_centres.hpp) make the two runs equal bit for bit.
TEST(MultiMaterialRun, ResultsDoNotDependOnHowTheMeshIsCutIntoPatches) {
  PBX_SKIP_UNDER_ASAN("two corner runs (7 s in the OpenMP build); a property of the arithmetic, not of memory");
  auto run = [](const std::string& out, int patch_x, int patch_y) {
    return run_shipped_deck("inputs/paper/corner.xml", out,
                            {"Mesh/cells_x=100", "Mesh/cells_y=60", "Mesh/patch_cells_x=" + std::to_string(patch_x),
                             "Mesh/patch_cells_y=" + std::to_string(patch_y), "Probes/centreline/points=60"});
  };
  auto squares = run("corner_patches_10x10", 10, 10);
  auto oblongs = run("corner_patches_20x12", 20, 12);
  ASSERT_EQ(squares->clock().step, oblongs->clock().step);
  const std::vector<double> a = global_datasets(*squares, 100, 60), b = global_datasets(*oblongs, 100, 60);
  ASSERT_EQ(a.size(), b.size());
  long differ = 0;
  for (size_t n = 0; n < a.size(); ++n) differ += !(a[n] == b[n]) && !(std::isnan(a[n]) && std::isnan(b[n]));
  EXPECT_EQ(differ, 0) << "values differing, of " << a.size();
}

TEST(MultiMaterialRun, ShippedRefinedCornerDeckKeepsTheInterfacesOnTheFinestLevel) {
  // inputs/paper/corner_refined.xml as shipped but on 3 levels (finest 1.25 um) and to 1 ns:
  // it reads, refines the HMX-Estane interface and the notch to level 2, leaves the crystal's
  // depths coarser, and runs with its probe.
  auto sim = run_shipped_deck("inputs/paper/corner_refined.xml", "corner_refined_coarse",
                              {"Mesh/max_level=2", "Probes/centreline/points=48"});
  // The level of the patch holding a point (-1: on another rank).
  auto level_at = [&](double x, double y) {
    const pbxshock::Mesh& mesh = sim->mesh();
    for (int p = 0; p < mesh.num_local(); ++p) {
      const auto& g = mesh.geometry(p);
      if (x >= g.x0[0] && x < g.x0[0] + mesh.shape().n[0] * g.dx[0] && y >= g.x0[1] &&
          y < g.x0[1] + mesh.shape().n[1] * g.dx[1])
        return mesh.tree().leaf(mesh.local_gids()[p]).level;
    }
    return -1;
  };
  // On the flat interface (y = 80 um) and on the notch's faces (45 degrees from the apex at
  // (100, 50) um): level 2. Deep in the crystal, which the shock has not reached, 40 um from
  // the notch: coarser.
  for (const auto& point : {std::array<double, 2>{20e-6, 80e-6}, {180e-6, 79e-6}, {85e-6, 65e-6}, {100e-6, 51e-6}}) {
    const int level = level_at(point[0], point[1]);
    if (level >= 0) EXPECT_EQ(level, 2) << point[0] << ", " << point[1];
  }
  const int deep = level_at(20e-6, 10e-6);
  if (deep >= 0) EXPECT_LT(deep, 2);
  if (rank() == 0) {
    const auto rows = testing_helpers::csv_rows(test_output_path("corner_refined_coarse/probe_centreline.csv"));
    EXPECT_GT(rows.size(), 48u);
  }
}

// Updating each material only on the patches its levelset reaches must change nothing: the
// other patches hold the far state, which the ghost-fluid extension writes there anyway.
namespace {
long differing_values(pbxshock::Simulation& a, pbxshock::Simulation& b) {
  const auto x = testing_helpers::checkpoint_state(a), y = testing_helpers::checkpoint_state(b);
  EXPECT_EQ(x.size(), y.size());
  long differ = 0;
  for (size_t n = 0; n < std::min(x.size(), y.size()); ++n) differ += !(x[n] == y[n]);
  return differ;
}
pbxshock::GhostFluidSolver& solver_of(pbxshock::Simulation& sim) {
  return dynamic_cast<pbxshock::MultiMaterialRun&>(sim.model()).solver();
}
// Over all ranks: the patches material m's last step updated, or (m < 0) all patches.
int patches_updated(pbxshock::Simulation& sim, int m) {
  int local = m < 0 ? sim.mesh().num_local() : solver_of(sim).active_patch_count(m), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return total;
}
}  // namespace

// Every kernel a solid uses: 16 patches; HMX and Estane each miss a row of them and the pore's
// gas most. (In 20 steps the interfaces move a tiny fraction of a cell.)
TEST(MultiMaterialRun, SkippingFarPatchesChangesNothingBitForBit) {
  std::ostringstream log;
  auto deck = [](const std::string& name, bool skip) {
    return testing_helpers::three_phase_deck(name)
        .set("Mesh/cells_x", 64)
        .set("Mesh/cells_y", 64)
        .set("Time/max_steps", 20)
        .set("Levelsets/skip_far_patches", skip);
  };
  auto skipping = testing_helpers::run_deck(deck("multi_skip", true), log);
  auto everywhere = testing_helpers::run_deck(deck("multi_noskip", false), log);
  ASSERT_EQ(skipping->clock().step, 20);
  ASSERT_EQ(patches_updated(*skipping, -1), 16);
  for (int m = 0; m < solver_of(*skipping).count(); ++m) {
    EXPECT_LT(patches_updated(*skipping, m), 16) << "material " << m << " skipped no patch";
    EXPECT_EQ(patches_updated(*everywhere, m), 16);
  }
  EXPECT_LE(patches_updated(*skipping, 2), 6);  // the gas: the pore's 4 patches and their band
  EXPECT_EQ(differing_values(*skipping, *everywhere), 0);
  EXPECT_EQ(skipping->clock().time, everywhere->clock().time);
}

// The margin for the interface's motion: a heavy gas bubble carried at 300 m/s (a quarter of a
// cell per step) crosses from patch to patch in 80 steps, so cells that turn real within a
// step must have been updated as ghosts. (With no margin past the real cells, values differ.)
TEST(MultiMaterialRun, SkippingFarPatchesFollowsAMovingBubbleBitForBit) {
  std::ostringstream log;
  auto deck = [](const std::string& name, bool skip) {
    auto d = testing_helpers::small_deck(name);
    d.set("Mesh/cells_x", 64).set("Mesh/cells_y", 64).set("Mesh/x_max", 0.064).set("Mesh/y_max", 0.064);
    d.set("Time/end_time", 1.0).set("Time/max_steps", 80).set("Levelsets/skip_far_patches", skip);
    d.set("Geometry/drop/type", "circle").set("Geometry/drop/x", 0.02).set("Geometry/drop/y", 0.032).set("Geometry/drop/radius", 0.008);
    d.set("Geometry/around/type", "difference").set("Geometry/around/of", "box, drop");
    d.set("Geometry/box/type", "rectangle").set("Geometry/box/x_low", -1.0).set("Geometry/box/y_low", -1.0)
        .set("Geometry/box/x_high", 1.0).set("Geometry/box/y_high", 1.0);
    for (const char* m : {"heavy", "light"})
      d.set(std::string("Materials/") + m + "/Initial Condition/Uniform/pressure", 1e5)
          .set(std::string("Materials/") + m + "/Initial Condition/Uniform/velocity_x", 300.0);
    d.set("Materials/heavy/region", "drop").set("Materials/heavy/Initial Condition/Uniform/density", 5.0);
    d.set("Materials/light/region", "around").set("Materials/light/Initial Condition/Uniform/density", 1.0);
    return d;
  };
  auto skipping = testing_helpers::run_deck(deck("multi_skip_bubble", true), log);
  auto everywhere = testing_helpers::run_deck(deck("multi_noskip_bubble", false), log);
  ASSERT_EQ(skipping->clock().step, 80);
  EXPECT_LE(patches_updated(*skipping, 0), 9);  // the bubble's patches and their band
  EXPECT_EQ(differing_values(*skipping, *everywhere), 0);
}
