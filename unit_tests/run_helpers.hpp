// Helpers for tests that run whole problems in-process: run a deck (deck_builder.hpp, or a
// shipped one), and pull the output fields of a run back as plain arrays.
#pragma once
#include <mpi.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/variables.hpp"
#include "deck_builder.hpp"
#include "input/deck_reader.hpp"
#include "output/derived_fields.hpp"
#include "run/run_config.hpp"
#include "run/simulation.hpp"

namespace testing_helpers {

// Field `f` of every interior cell, with cell-centre coordinates (this rank's patches).
struct CellSamples {
  std::vector<double> x, y, value;
};

inline CellSamples samples(pbxshock::Simulation& sim, int field) {
  auto h = sim.host_output_fields();
  const auto& s = sim.mesh().shape();
  CellSamples out;
  for (int p = 0; p < sim.mesh().num_local(); ++p) {
    const auto& g = sim.mesh().geometry(p);
    for (int k = s.begin(2); k < s.end(2); ++k)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          out.x.push_back(g.centre(0, i - s.ng[0]));
          out.y.push_back(g.centre(1, j - s.ng[1]));
          out.value.push_back(h(p, field, k, j, i));
        }
  }
  return out;
}

// Runs a deck given as a parameter list (e.g. a shipped deck with overrides), as the
// executable would after reading it. Returns the simulation for inspection; throws what the
// run throws (InputError, RunError: core/error.hpp).
inline std::unique_ptr<pbxshock::Simulation> run_deck_list(const Teuchos::ParameterList& user, std::ostream& log) {
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(user, &defaulted);
  auto sim = std::make_unique<pbxshock::Simulation>(config, defaulted, log);
  sim->run();
  return sim;
}

// Runs a deck made with the deck builder.
inline std::unique_ptr<pbxshock::Simulation> run_deck(const DeckBuilder& deck, std::ostream& log) {
  return run_deck_list(deck.list(), log);
}

// A deck shipped under inputs/, read as a user would give it.
inline Teuchos::ParameterList shipped_deck(const std::string& relative) {
  return pbxshock::read_deck_file(std::string(PBX_SOURCE_DIR) + "/" + relative);
}

// Field `name` of every interior cell (see samples()).
inline CellSamples samples(pbxshock::Simulation& sim, const std::string& name) {
  const int f = sim.field_index(name);
  if (f < 0) throw std::runtime_error("no output field " + name);
  return samples(sim, f);
}

// Mean of a field over the cells with x in [a, b] (all ranks).
double global_sum(double v);
inline double mean_over(pbxshock::Simulation& sim, const std::string& name, double a, double b) {
  const auto s = samples(sim, name);
  double sum = 0, n = 0;
  for (size_t k = 0; k < s.x.size(); ++k)
    if (s.x[k] >= a && s.x[k] <= b) { sum += s.value[k]; n += 1; }
  return global_sum(sum) / global_sum(n);
}

// The largest x (1D runs, all ranks) where field `name` is still beyond `level` coming from
// the left: the position of a right-running front, interpolated linearly between cells.
inline double front_position(pbxshock::Simulation& sim, const std::string& name, double level, bool rising_to_left) {
  const auto s = samples(sim, name);
  std::vector<std::pair<double, double>> xv;
  for (size_t k = 0; k < s.x.size(); ++k) xv.push_back({s.x[k], s.value[k]});
  // Gather every rank's cells on all ranks (1D runs are small).
  int n = int(xv.size()), nranks;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  std::vector<int> counts(nranks), offsets(nranks, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < nranks; ++r) offsets[r] = offsets[r - 1] + 2 * counts[r - 1];
  std::vector<int> counts2(nranks);
  for (int r = 0; r < nranks; ++r) counts2[r] = 2 * counts[r];
  std::vector<double> mine, all(offsets.back() + counts2.back());
  for (auto& p : xv) { mine.push_back(p.first); mine.push_back(p.second); }
  MPI_Allgatherv(mine.data(), 2 * n, MPI_DOUBLE, all.data(), counts2.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  std::vector<std::pair<double, double>> cells;
  for (size_t k = 0; k + 1 < all.size(); k += 2) cells.push_back({all[k], all[k + 1]});
  std::sort(cells.begin(), cells.end());
  double front = -1;
  for (size_t k = 0; k + 1 < cells.size(); ++k) {
    const double a = cells[k].second - level, b = cells[k + 1].second - level;
    const bool crosses = rising_to_left ? (a >= 0 && b < 0) : (a <= 0 && b > 0);
    if (crosses) front = cells[k].first + (cells[k + 1].first - cells[k].first) * a / (a - b);
  }
  return front;
}

// The conserved variables of this rank's interior cells (2D runs), for bit-for-bit comparisons.
inline std::vector<double> conserved_interior(pbxshock::Simulation& sim) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.solver().conserved());
  const auto& s = sim.mesh().shape();
  std::vector<double> v;
  for (int p = 0; p < sim.mesh().num_local(); ++p)
    for (int q = 0; q < pbxshock::cons::count; ++q)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) v.push_back(h(p, q, 0, j, i));
  return v;
}

// Every value a checkpoint of the run would hold (all packs and levelsets, interior cells),
// in a fixed order: what "bit for bit" compares.
inline std::vector<double> checkpoint_state(pbxshock::Simulation& sim) {
  const auto& s = sim.mesh().shape();
  std::vector<double> v;
  for (const auto& f : sim.model().checkpoint_fields()) {
    auto h = Kokkos::create_mirror(Kokkos::HostSpace(), f.pack);
    Kokkos::deep_copy(h, f.pack);
    for (int p = 0; p < sim.mesh().num_local(); ++p)
      for (int k = s.begin(2); k < s.end(2); ++k)
        for (int j = s.begin(1); j < s.end(1); ++j)
          for (int i = s.begin(0); i < s.end(0); ++i) v.push_back(h(p, f.var, k, j, i));
  }
  return v;
}

// The numeric rows of a CSV file with one header line.
inline std::vector<std::vector<double>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

// Sum over all ranks (tests that integrate errors over this rank's cells).
inline double global_sum(double v) {
  double s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

// Largest value over all ranks.
inline double global_max(double v) {
  double m = 0;
  MPI_Allreduce(&v, &m, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return m;
}

// A periodic 2D gas box, 48 x 32 cells in patches of 16, to t = 0.15: quadrants with an
// off-centre high-pressure corner make shocks in x and y (conservation, restart, refinement).
inline DeckBuilder periodic_blast_deck(const std::string& dir) {
  return small_deck(dir)
      .set("Time/end_time", 0.15)
      .set("Mesh/cells_x", 48)
      .set("Mesh/cells_y", 32)
      .set("Mesh/patch_cells_x", 16)
      .set("Mesh/patch_cells_y", 16)
      .set("Boundary/x_low", "periodic")
      .set("Boundary/x_high", "periodic")
      .set("Boundary/y_low", "periodic")
      .set("Boundary/y_high", "periodic")
      .set("Initial Condition/type", "quadrants")
      .set("Initial Condition/Quadrants/x_split", 0.37)
      .set("Initial Condition/Quadrants/y_split", 0.61)
      .set("Initial Condition/Quadrants/NE_density", 1.5)
      .set("Initial Condition/Quadrants/NE_pressure", 1.5)
      .set("Initial Condition/Quadrants/NE_velocity_x", 0.3)
      .set("Initial Condition/Quadrants/NW_density", 0.5)
      .set("Initial Condition/Quadrants/NW_pressure", 0.3)
      .set("Initial Condition/Quadrants/NW_velocity_y", -0.2)
      .set("Initial Condition/Quadrants/SW_density", 0.2)
      .set("Initial Condition/Quadrants/SW_pressure", 0.1)
      .set("Initial Condition/Quadrants/SE_density", 1.0)
      .set("Initial Condition/Quadrants/SE_pressure", 2.0);
}

}  // namespace testing_helpers
