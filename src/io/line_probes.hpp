// Line probes: output fields sampled at equally spaced points along lines, every N steps,
// into probe_<name>.csv (long format: one row per point per sample), for y-t diagrams.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/csv_series.hpp"
#include "io/output_config.hpp"
#include "material/material.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

class LinePlotProbes {
 public:
  LinePlotProbes(const std::vector<ProbeSpec>& specs, const Mesh& mesh, const MaterialModel& material,
                 const std::string& directory, long restart_step);
  // Samples every probe due at this step (collective).
  void sample(long step, double time, const Pack5& u);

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
  MaterialModel material_;
  int num_fields_;
};

}  // namespace pbxshock
