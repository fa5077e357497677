// The checks before a run (run/preflight, run/memory_estimate, io/output_directory):
//  - the memory estimate against what a run really allocates: every Kokkos View, byte for
//    byte (through the Kokkos Tools allocation callbacks), and the host structures of the mesh
//    against the heap's growth (mallinfo2);
//  - a run that cannot start (a mesh too large for the index types or the memory, an output
//    directory that is a file or cannot be written, a deck of another name, a missing
//    checkpoint) stops through the real executable with exit code 2, one line naming the
//    parameter, and no output directory;
//  - restarts take the latest complete checkpoint and never a .partial.
#include <gtest/gtest.h>
#include <malloc.h>
#include <mpi.h>

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "deck_builder.hpp"
#include "io/checkpoint.hpp"
#include "input/deck_reader.hpp"
#include "io/output_directory.hpp"
#include "mesh/flux_correction_plan.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/mesh.hpp"
#include "run/memory_estimate.hpp"
#include "run/preflight.hpp"
#include "run/simulation.hpp"
#include "run_command.hpp"
#include "run_helpers.hpp"
#include "test_paths.hpp"
#include "three_phase_deck.hpp"

using testing_helpers::DeckBuilder;
using testing_helpers::small_deck;
using testing_helpers::test_output_path;
namespace fs = std::filesystem;

namespace {

int world_rank() {
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int world_size() {
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// Live bytes of Kokkos allocations while the callbacks are installed.
// By label too, to tell which estimate item is off when a test fails. Kokkos' own runtime
// buffers (labels "Kokkos::...": the Serial space's team scratch, which it allocates the first
// time a kernel asks for it and keeps) belong to the library, not to the run, and are left
// out, as the estimate leaves out the libraries' memory (docs/output.md).
struct ViewLedger {
  static inline int64_t live = 0;
  static inline std::map<std::string, int64_t> by_label;
  static bool kokkos_own(const char* label) { return std::string(label).rfind("Kokkos::", 0) == 0; }
  static void allocate(Kokkos_Profiling_SpaceHandle, const char* label, const void*, uint64_t size) {
    if (kokkos_own(label)) return;
    live += int64_t(size);
    by_label[label] += int64_t(size);
  }
  static void deallocate(Kokkos_Profiling_SpaceHandle, const char* label, const void*, uint64_t size) {
    if (kokkos_own(label)) return;
    live -= int64_t(size);
    if ((by_label[label] -= int64_t(size)) == 0) by_label.erase(label);
  }
};

// Bytes of the Kokkos Views a Simulation of `deck` holds once constructed, and the patches it
// then holds on this rank (a refined deck's initial regrids change them).
struct Allocated {
  double bytes = 0;
  int local_patches = 0;
  pbxshock::MeshTableSizes tables, counted;  // as built, and as counted on its tree
  std::map<std::string, int64_t> by_label;
};

// The two sides of a mismatch, for the failure message.
std::string itemised(const Allocated& a, const pbxshock::MemoryEstimate& e) {
  std::ostringstream o;
  o << "allocated views by label:\n";
  for (const auto& [label, bytes] : a.by_label) o << "  " << label << " " << bytes << "\n";
  o << "estimated views:\n";
  for (const auto& item : e.items)
    if (item.view && !item.transient) o << "  " << item.what << " " << item.bytes << "\n";
  return o.str();
}
Allocated views_allocated_by(const Teuchos::ParameterList& deck) {
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(deck, &defaulted);
  std::ostringstream log;
  // (get_callbacks/set_callbacks would restore a loaded tool's callbacks, but their EventSet
  // copy crashes in this Kokkos; the tests load no tool.)
  ViewLedger::live = 0;
  ViewLedger::by_label.clear();
  Kokkos::Tools::Experimental::set_allocate_data_callback(ViewLedger::allocate);
  Kokkos::Tools::Experimental::set_deallocate_data_callback(ViewLedger::deallocate);
  Allocated a;
  {
    pbxshock::Simulation sim(config, defaulted, log);
    a.bytes = double(ViewLedger::live);
    a.by_label = ViewLedger::by_label;
    a.local_patches = sim.mesh().num_local();
    a.tables = sim.mesh().table_sizes();
    const pbxshock::Mesh& m = sim.mesh();
    pbxshock::count_halo_tables(m.replicated_tree(), m.partition(), m.shape(), m.boundaries(), m.rank(), a.counted);
    pbxshock::count_flux_correction_tables(m.replicated_tree(), m.partition(), m.shape(), m.rank(), a.counted);
  }
  Kokkos::Tools::Experimental::set_allocate_data_callback(nullptr);
  Kokkos::Tools::Experimental::set_deallocate_data_callback(nullptr);
  return a;
}

pbxshock::MemoryEstimate estimate_for(const Teuchos::ParameterList& deck) {
  const auto config = pbxshock::read_run_config(deck);
  const long patches = long(pbxshock::mesh_patches(config.mesh));
  return pbxshock::estimate_memory(config.mesh, config.material, config.output.probes, world_size(),
                                   double(pbxshock::patches_of_rank(patches, world_size(), world_rank())));
}

DeckBuilder hmx_deck(const std::string& name) {
  // Reacting, melting, conducting solid: stress branches, species and cell temperatures.
  DeckBuilder d = small_deck(name);
  d.set("Mesh/x_max", 32e-6)
      .set("Mesh/y_max", 32e-6)
      .set("Material/eos", "hmx_birch_murnaghan")
      .set("Material/thermal", "hmx_cp_table")
      .set("Material/strength", "elastic_plastic")
      .set("Material/melting", true)
      .set("Material/chemistry", "tarver")
      .set("Initial Condition/type", "uniform")
      .set("Initial Condition/Uniform/density", 1900.0)
      .set("Initial Condition/Uniform/pressure", 1e5);
  return d;
}

struct Case {
  std::string name;
  DeckBuilder deck;
};

std::vector<Case> estimate_cases() {
  std::vector<Case> c;
  c.push_back({"gas_2d", small_deck("estimate_gas_2d")});
  c.push_back({"gas_1d", small_deck("estimate_gas_1d").set("Mesh/dimensions", 1).set("Mesh/cells_x", 96)});
  c.push_back({"gas_3d", small_deck("estimate_gas_3d")
                             .set("Mesh/dimensions", 3)
                             .set("Mesh/cells_x", 16)
                             .set("Mesh/cells_y", 16)
                             .set("Mesh/cells_z", 16)
                             .set("Mesh/patch_cells_x", 8)
                             .set("Mesh/patch_cells_y", 8)
                             .set("Mesh/patch_cells_z", 8)});
  c.push_back({"hmx_2d", hmx_deck("estimate_hmx_2d")});
  c.push_back({"probes", small_deck("estimate_probes")
                             .set("Probes/a/end_x", 1.0)
                             .set("Probes/a/points", 37)
                             .set("Probes/b/end_y", 1.0)
                             .set("Probes/b/points", 5)});
  return c;
}

}  // namespace

// Every View a run allocates is in the estimate with its exact size (on one rank, where the
// halo buffers are empty; on more, the estimate bounds them from above).
TEST(MemoryEstimate, ViewsMatchWhatTheRunAllocates) {
  for (auto& c : estimate_cases()) {
    const double measured = views_allocated_by(c.deck.list()).bytes;
    const double estimated = estimate_for(c.deck.list()).views();
    ASSERT_GT(measured, 0) << c.name << ": the Kokkos allocation callbacks saw nothing";
    if (world_size() == 1) {
      EXPECT_EQ(estimated, measured) << c.name;
    } else {
      EXPECT_GE(estimated, measured) << c.name;
      EXPECT_LE(estimated, 1.3 * measured) << c.name;
    }
  }
}

// The estimate of a deck's whole run (estimate_run_memory): with Materials, and on a refined
// mesh after its initial regrids, for the patches it then holds. A regrid checks that figure,
// for the new patch count, before it allocates (Simulation::regrid_memory_text).
TEST(MemoryEstimate, RunEstimateMatchesMaterialsAndRefinedMeshes) {
  std::vector<Case> cases;
  cases.push_back({"three_phase", testing_helpers::three_phase_deck("estimate_three_phase")});
  cases.push_back({"refined_gas", testing_helpers::periodic_blast_deck("estimate_refined_gas")
                                      .set("Mesh/patch_cells_x", 8)
                                      .set("Mesh/patch_cells_y", 8)
                                      .set("Mesh/max_level", 2)
                                      .set("Refinement/density_jump", 0.15)});
  cases.push_back({"refined_three_phase", testing_helpers::three_phase_deck("estimate_refined_three_phase")
                                              .set("Mesh/patch_cells_x", 16)
                                              .set("Mesh/patch_cells_y", 16)
                                              .set("Mesh/max_level", 1)});
  // Coarse and fine patches side by side: the levelset bands refine the rows of patches about
  // the crystal surface and the pore (a buffer of 3 cells, not of one patch), and the patches
  // of the binder above stay coarse, so the coarse buffers, prolongations and flux-correction
  // lists of several materials count.
  cases.push_back({"refined_three_phase_coarse_fine", testing_helpers::three_phase_deck("estimate_refined_three_phase_cf")
                                                          .set("Mesh/cells_x", 64)
                                                          .set("Mesh/cells_y", 64)
                                                          .set("Mesh/patch_cells_x", 16)
                                                          .set("Mesh/patch_cells_y", 16)
                                                          .set("Mesh/max_level", 1)
                                                          .set("Refinement/buffer_cells", 3)});
  for (auto& c : cases) {
    const auto config = pbxshock::read_run_config(c.deck.list());
    const Allocated a = views_allocated_by(c.deck.list());
    ASSERT_GT(a.bytes, 0) << c.name;
    if (config.mesh.max_level > 0) {  // the initial regrids did refine
      long patches = a.local_patches;
      MPI_Allreduce(MPI_IN_PLACE, &patches, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
      EXPECT_GT(double(patches), pbxshock::mesh_patches(config.mesh)) << c.name;
    }
    // The tables as a regrid's check counts them on a tree, against those the mesh built.
    EXPECT_EQ(a.counted.ghost_entries, a.tables.ghost_entries) << c.name;
    EXPECT_EQ(a.counted.prolongations, a.tables.prolongations) << c.name;
    EXPECT_EQ(a.counted.prolongation_groups, a.tables.prolongation_groups) << c.name;
    EXPECT_EQ(a.counted.coarse_cells, a.tables.coarse_cells) << c.name;
    EXPECT_EQ(a.counted.flux_entries, a.tables.flux_entries) << c.name;
    EXPECT_EQ(a.counted.flux_sends, a.tables.flux_sends) << c.name;
    if (c.name == "refined_gas" || c.name == "refined_three_phase_coarse_fine") {
      // The cases with coarse-fine faces (on some rank: on 2, one may hold fine patches only).
      long tables[4] = {a.tables.prolongations, a.tables.coarse_cells, a.tables.flux_entries, a.tables.prolongation_groups};
      MPI_Allreduce(MPI_IN_PLACE, tables, 4, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
      EXPECT_GT(tables[0], 0) << c.name << ": prolongations";
      EXPECT_GT(tables[1], 0) << c.name << ": coarse buffer cells";
      EXPECT_GT(tables[2], 0) << c.name << ": flux-correction entries";
      // Several rows share their parent's stencil; a group holds at most prolongation_group_rows.
      EXPECT_GT(tables[3], 0) << c.name << ": prolongation groups";
      EXPECT_LT(tables[3], tables[0]) << c.name << ": prolongation groups";
      EXPECT_GE(pbxshock::prolongation_group_rows * tables[3], tables[0]) << c.name << ": prolongation groups";
    }
    const pbxshock::MemoryEstimate e = pbxshock::estimate_run_memory(config, world_size(), a.local_patches, &a.tables);
    const double estimated = e.views();
    std::cout << c.name << ": " << a.local_patches << " patches on this rank, views " << a.bytes << " bytes, estimated "
              << estimated << std::endl;
    if (world_size() == 1) {
      EXPECT_EQ(estimated, a.bytes) << c.name << "\n" << itemised(a, e);
    } else {
      EXPECT_GE(estimated, a.bytes) << c.name;
      EXPECT_LE(estimated, 1.3 * a.bytes) << c.name;
    }
  }
}

// The mesh's host structures (the replicated tree, geometry, halo plan) against the heap: a
// mesh of many small patches, where they are most of the memory.
TEST(MemoryEstimate, MeshHostStructuresMatchTheHeap) {
  if (world_size() > 1) GTEST_SKIP() << "one-rank heap measurement";
#if defined(__SANITIZE_ADDRESS__)
  // mallinfo2 reports glibc's heap, which AddressSanitizer replaces with its own allocator
  // (it reads 0 there); the Serial and OpenMP flavours run this measurement.
  GTEST_SKIP() << "glibc heap statistics are not available under AddressSanitizer";
#endif
  pbxshock::MeshSpec spec;
  spec.cells = {512, 512, 1};
  spec.patch_cells = {4, 4, 1};
  pbxshock::BoundaryConditions bc;
  const pbxshock::MaterialModel gas;
  const auto e = pbxshock::estimate_memory(spec, gas, {}, 1, pbxshock::mesh_patches(spec));
  const double expected = e.item("patch tree") + e.item("patch geometry") + e.item("patch geometry views") +
                          e.item("ghost map") + e.item("flux correction plan");
  const size_t before = mallinfo2().uordblks + mallinfo2().hblkhd;
  double grew;
  {
    pbxshock::Mesh mesh(spec, bc, 0, 1, gas.vars);
    grew = double(mallinfo2().uordblks + mallinfo2().hblkhd) - double(before);
  }
  EXPECT_GT(grew, 0.9 * expected) << "estimated " << expected << " bytes";
  EXPECT_LT(grew, 1.1 * expected) << "estimated " << expected << " bytes";
  // The tree alone, which every rank holds whatever its share of the patches.
  const size_t tree_before = mallinfo2().uordblks + mallinfo2().hblkhd;
  {
    pbxshock::ReplicatedForest tree(2, {128, 128, 1}, {false, false, false}, 0);
    const double tree_grew = double(mallinfo2().uordblks + mallinfo2().hblkhd) - double(tree_before);
    EXPECT_NEAR(tree_grew, e.item("patch tree"), 0.05 * e.item("patch tree"));
  }
}

TEST(MemoryEstimate, PartitionCountsEveryPatchOnce) {
  for (long total : {1L, 7L, 64L, 1000003L})
    for (int n : {1, 2, 3, 16, 7}) {
      if (n > total) continue;
      long sum = 0, most = 0;
      for (int r = 0; r < n; ++r) {
        // The rule of the mesh's block partition: patch g belongs to rank floor(g * n / total).
        long own = 0;
        if (total < 100000)
          for (long g = 0; g < total; ++g) own += (g * n) / total == r;
        else
          own = pbxshock::patches_of_rank(total, n, r);
        EXPECT_EQ(pbxshock::patches_of_rank(total, n, r), own) << total << " patches, rank " << r << " of " << n;
        sum += own;
        most = std::max(most, own);
      }
      EXPECT_EQ(sum, total);
      EXPECT_LE(most, (total + n - 1) / n);
    }
}

TEST(MemoryEstimate, ByteText) {
  EXPECT_EQ(pbxshock::byte_text(512), "512 B");
  EXPECT_EQ(pbxshock::byte_text(21.4e12), "21.4 TB");
  EXPECT_EQ(pbxshock::byte_text(2.2e10), "22.0 GB");
  EXPECT_EQ(pbxshock::byte_text(999.6e6), "1.00 GB");
  EXPECT_EQ(pbxshock::byte_text(3.14e3), "3.14 kB");
}

// The message of a mesh that does not fit: what is needed, what there is, and where from.
TEST(Preflight, TooLargeMeshMessage) {
  const auto config = pbxshock::read_run_config(
      small_deck("preflight_unused").set("Mesh/cells_x", 1048576).set("Mesh/cells_y", 1048576)
          .set("Mesh/patch_cells_x", 4096).set("Mesh/patch_cells_y", 4096).list());
  EXPECT_EQ(pbxshock::mesh_index_problem(config.mesh), "");
  const double need = pbxshock::estimate_total_memory(config.mesh, config.material, {}, 1);
  EXPECT_GT(need, 1e14);  // 1.1e12 cells of 24 values
  const std::string m = pbxshock::memory_problem(config, 1, 1, need, {22.1e9, "MemAvailable in /proc/meminfo"});
  EXPECT_EQ(m.rfind("Mesh: 1048576 x 1048576 cells need ", 0), 0u) << m;
  EXPECT_NE(m.find(" TB of memory on this node"), std::string::npos) << m;
  EXPECT_NE(m.find("but this node has 22.1 GB available (MemAvailable in /proc/meminfo)"), std::string::npos) << m;
  EXPECT_EQ(pbxshock::memory_problem(config, 1, 1, need, {2 * need, "test"}), "");
  // Sixteen-cell patches: more patches than a patch index holds.
  const auto fine = pbxshock::read_run_config(
      small_deck("preflight_unused").set("Mesh/cells_x", 1048576).set("Mesh/cells_y", 1048576).list());
  EXPECT_NE(pbxshock::mesh_index_problem(fine.mesh).find("4294967296 patches exceed"), std::string::npos);
}

TEST(Preflight, OutputDirectoryProblems) {
  if (world_rank() != 0) return;  // filesystem checks are rank 0's
  const std::string file = test_output_path("preflight_a_file");
  std::ofstream(file) << "x";
  EXPECT_EQ(pbxshock::output_directory_problem(file), "exists and is not a directory");
  EXPECT_EQ(pbxshock::output_directory_problem(file + "/sub/dir"), "cannot be created: \"" + file + "\" is not a directory");
  // A creatable directory passes and is not left behind (the run creates it when it writes).
  const std::string fresh = test_output_path("preflight_fresh");
  fs::remove_all(fresh);
  EXPECT_EQ(pbxshock::output_directory_problem(fresh + "/a/b"), "");
  EXPECT_FALSE(fs::exists(fresh));
  // An existing directory passes and keeps no probe file.
  fs::create_directories(fresh);
  EXPECT_EQ(pbxshock::output_directory_problem(fresh), "");
  EXPECT_TRUE(fs::is_empty(fresh));
  // /proc takes no files, even from root (whom permission bits do not stop).
  EXPECT_EQ(pbxshock::output_directory_problem("/proc/self").rfind("is not writable: ", 0), 0u);
}

TEST(Preflight, RestartTakesTheLatestCompleteCheckpoint) {
  if (world_rank() != 0) return;
  EXPECT_EQ(pbxshock::checkpoint_step("checkpoint_000120.h5"), 120);
  EXPECT_EQ(pbxshock::checkpoint_step("checkpoint_1234567.h5"), 1234567);
  EXPECT_EQ(pbxshock::checkpoint_step("checkpoint_000130.h5.partial"), -1);
  EXPECT_EQ(pbxshock::checkpoint_step("checkpoint_12.h5"), -1);
  EXPECT_EQ(pbxshock::checkpoint_step("fields_000001.h5"), -1);
  const std::string dir = test_output_path("preflight_latest");
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(pbxshock::resolve_restart(dir), pbxshock::InputError);  // none yet
  for (const char* f : {"checkpoint_000100.h5", "checkpoint_000990.h5", "checkpoint_001000.h5.partial", "checkpoint_x.h5"})
    std::ofstream(dir + "/" + f) << "x";
  fs::create_directories(dir + "/checkpoint_002000.h5");  // a directory of that name is no checkpoint
  EXPECT_EQ(pbxshock::latest_checkpoint(dir), dir + "/checkpoint_000990.h5");
  EXPECT_EQ(pbxshock::resolve_restart(dir), dir + "/checkpoint_000990.h5");
  EXPECT_EQ(pbxshock::resolve_restart(dir + "/checkpoint_000100.h5"), dir + "/checkpoint_000100.h5");
  EXPECT_THROW(pbxshock::resolve_restart(dir + "/checkpoint_000111.h5"), pbxshock::InputError);
  EXPECT_EQ(pbxshock::resolve_restart(""), "");
}

// Through the executable, as a user meets them: exit code 2, one line, no output directory.
TEST(Preflight, RunsThatCannotStartExitWith2AndWriteNothing) {
  // Each case starts its own process, which cannot start MPI inside an mpirun job.
  if (world_size() > 1) GTEST_SKIP() << "runs the executable";
  struct Bad {
    std::string name, text, expected;
  };
  const auto deck = [](const std::string& name) { return small_deck("preflight_out_" + name); };
  const std::string file = test_output_path("preflight_exe_a_file");
  std::ofstream(file) << "x";
  const auto with_root = [](const std::string& xml, const std::string& head) { return head + xml.substr(xml.find('\n')); };
  const std::string empty_dir = test_output_path("preflight_exe_empty");
  fs::create_directories(empty_dir);
  const std::vector<Bad> cases = {
      {"memory", deck("memory").set("Mesh/cells_x", 1048576).set("Mesh/cells_y", 1048576)
                     .set("Mesh/patch_cells_x", 4096).set("Mesh/patch_cells_y", 4096).xml(),
       "of memory on this node"},
      {"patch_count", deck("patch_count").set("Mesh/cells_x", 1048576).set("Mesh/cells_y", 1048576).xml(),
       "patches exceed the 2147483647 a patch index holds"},
      {"dir_is_file", deck("dir_is_file").set("Output/directory", file).xml(),
       "Output/directory: \"" + file + "\" exists and is not a directory"},
      {"dir_under_file", deck("dir_under_file").set("Output/directory", file + "/out").xml(),
       "Output/directory: \"" + file + "/out\" cannot be created: \"" + file + "\" is not a directory"},
      {"dir_unwritable", deck("dir_unwritable").set("Output/directory", "/proc/self").xml(),
       "Output/directory: \"/proc/self\" is not writable"},
      {"root_name", with_root(deck("root_name").xml(), "<ParameterList name=\"other\">"),
       "deck: the top <ParameterList> must be named \"pbxshock\", found name=\"other\""},
      {"root_unnamed", with_root(deck("root_unnamed").xml(), "<ParameterList>"),
       "must be named \"pbxshock\", found no name"},
      {"restart_missing", deck("restart_missing").set("Output/restart_from", empty_dir + "/checkpoint_000010.h5").xml(),
       "Output/restart_from: \"" + empty_dir + "/checkpoint_000010.h5\" does not exist"},
      {"restart_empty_dir", deck("restart_empty_dir").set("Output/restart_from", empty_dir).xml(),
       "holds no complete checkpoint"},
  };
  for (const auto& c : cases) {
    const std::string path = test_output_path("preflight_" + c.name + ".xml");
    std::ofstream(path) << c.text;
    const std::string out = test_output_path("preflight_out_" + c.name);
    fs::remove_all(out);
    const auto o = testing_helpers::run_command(std::string(PBX_EXECUTABLE) + " " + path);
    EXPECT_EQ(o.exit_code, 2) << c.name << ": " << o.output;
    EXPECT_NE(o.output.find(c.expected), std::string::npos) << c.name << ": expected \"" << c.expected << "\" in: " << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << c.name << ": one line expected: " << o.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": output written despite the bad input";
  }
}

// deck_defaulted.xml is a deck the strict reader takes (Teuchos' writer adds a <Validators/>
// element, which Simulation drops): rerunning it reproduces the run.
TEST(DefaultedDeck, ReadsBackAsADeck) {
  const std::string dir = test_output_path("defaulted_deck");
  const auto deck = small_deck("defaulted_deck").set("Mesh/cells_x", 48).list();
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(deck, &defaulted);
  std::ostringstream log;
  { pbxshock::Simulation sim(config, defaulted, log); }
  MPI_Barrier(MPI_COMM_WORLD);
  Teuchos::ParameterList again;
  ASSERT_NO_THROW(again = pbxshock::read_deck_file(dir + "/deck_defaulted.xml"));
  const auto reread = pbxshock::read_run_config(again);
  EXPECT_EQ(reread.mesh.cells[0], 48);
  EXPECT_EQ(reread.output.directory, dir);
}
