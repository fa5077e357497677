// Line probes: output fields sampled at equally spaced points along lines, every N steps,
// into probe_<name>.csv (long format: one row per point per sample), for y-t diagrams. On a
// refined mesh a point samples the cell of the leaf that holds it.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/csv_series.hpp"
#include "io/output_config.hpp"
#include "output/derived_fields.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

class LinePlotProbes {
 public:
  // Fills values (n, fields) at cells (n, 4) = (local patch, k, j, i) of this rank.
  using CellSampler = std::function<void(const IntView2& cells, const RealView2& values)>;

  // `fields` are the columns every point gets, in the order the sampler writes them.
  LinePlotProbes(const std::vector<ProbeSpec>& specs, const Mesh& mesh, const std::vector<OutputField>& fields,
                 const std::string& directory, long restart_step);
  // Finds the cells anew, on a mesh that replaced the one they were found on (a regrid): each
  // point samples the leaf that holds it, whatever its level.
  void relocate(const Mesh& mesh);
  // Samples every probe due at this step (collective).
  void sample(long step, double time, const CellSampler& sampler);

 private:
  struct Probe {
    ProbeSpec spec;
    std::unique_ptr<CsvSeries> csv;
    IntView2 cells;                   // (points owned here, 4)
    std::vector<int> point_of_cell;   // which probe point each local cell serves
    std::vector<double> s, x[3];      // arc length and position of every point
    RealView2 values;
  };
  std::vector<Probe> probes_;
  int num_fields_;
};

}  // namespace pbxshock
