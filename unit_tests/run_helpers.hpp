// Helpers for tests that run whole problems in-process: build a deck from text, run it, and
// pull the output fields of a 1D or 2D run back as plain arrays.
#pragma once
#include <mpi.h>

#include <sstream>
#include <string>
#include <vector>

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
