// Helpers for tests that run whole problems in-process: build a deck from text, run it, and
// pull the output fields of a 1D or 2D run back as plain arrays.
#pragma once
#include <mpi.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "input/deck_reader.hpp"
#include "core/variables.hpp"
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
          out.x.push_back(g.x0[0] + (i - s.ng[0] + 0.5) * g.dx[0]);
          out.y.push_back(g.x0[1] + (j - s.ng[1] + 0.5) * g.dx[1]);
          out.value.push_back(h(p, field, k, j, i));
        }
  }
  return out;
}

// Runs a deck given as XML text; output goes to `dir`. Returns the simulation for inspection.
inline std::unique_ptr<pbxshock::Simulation> run_deck(const std::string& xml, std::ostream& log) {
  const auto user = pbxshock::read_deck_string(xml, "test deck");
  Teuchos::ParameterList defaulted;
  const auto config = pbxshock::read_run_config(user, &defaulted);
  auto sim = std::make_unique<pbxshock::Simulation>(config, defaulted, log);
  sim->run();
  return sim;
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

inline std::string param(const std::string& name, const std::string& type, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}

}  // namespace testing_helpers
