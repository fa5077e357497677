// Line-probe sampling: each rank gathers the points inside its patches on the device, then a
// sum-reduction assembles every point on rank 0 (each point is owned by exactly one rank).
#include "io/line_probes.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pbxshock {

LinePlotProbes::LinePlotProbes(const std::vector<ProbeSpec>& specs, const Mesh& mesh, const std::vector<OutputField>& fields,
                               const std::string& dir, long restart_step)
    : num_fields_(int(fields.size())) {
  std::string header = "step,time,s,x,y,z";
  for (const auto& f : fields) header += "," + f.name;
  for (const auto& spec : specs) {
    Probe pr;
    pr.spec = spec;
    pr.csv = std::make_unique<CsvSeries>(dir + "/probe_" + spec.name + ".csv", header, restart_step, mesh.rank() == 0);
    const double length = std::sqrt(std::pow(spec.end[0] - spec.start[0], 2) + std::pow(spec.end[1] - spec.start[1], 2) +
                                    std::pow(spec.end[2] - spec.start[2], 2));
    for (int n = 0; n < spec.points; ++n) {
      const double f = spec.points == 1 ? 0.0 : double(n) / (spec.points - 1);
      for (int d = 0; d < 3; ++d) pr.x[d].push_back(spec.start[d] + f * (spec.end[d] - spec.start[d]));
      pr.s.push_back(f * length);
    }
    probes_.push_back(std::move(pr));
  }
  relocate(mesh);
}

void LinePlotProbes::relocate(const Mesh& mesh) {
  const auto& s = mesh.shape();
  const auto& m = mesh.spec();
  const Forest& tree = mesh.tree();
  const auto& mine = mesh.local_gids();
  for (auto& pr : probes_) {
    std::vector<std::array<int, 4>> cells;
    pr.point_of_cell.clear();
    for (int n = 0; n < pr.spec.points; ++n) {
      // The leaf that holds the point: its cell on each level's grid, from the finest down,
      // until one is a leaf (each point lies in exactly one).
      for (int level = tree.max_level(); level >= 0; --level) {
        const auto patches = tree.patches_at_level(level);
        LogicalLocation loc;
        loc.level = level;
        int local[3];
        for (int d = 0; d < 3; ++d) {
          const long ncell = patches[d] * s.n[d];
          long c = long(std::floor((pr.x[d][n] - m.lo[d]) / (m.hi[d] - m.lo[d]) * double(ncell)));
          c = std::min(std::max(c, 0L), ncell - 1);
          loc.lx[d] = c / s.n[d];
          local[d] = int(c - loc.lx[d] * s.n[d]) + s.ng[d];
        }
        const int gid = tree.find(loc);
        if (gid < 0) continue;
        const auto it = std::lower_bound(mine.begin(), mine.end(), gid);
        if (it != mine.end() && *it == gid) {
          cells.push_back({int(it - mine.begin()), local[2], local[1], local[0]});
          pr.point_of_cell.push_back(n);
        }
        break;
      }
    }
    pr.cells = IntView2("probe_cells", cells.size(), 4);
    auto h = Kokkos::create_mirror_view(pr.cells);
    for (size_t c = 0; c < cells.size(); ++c)
      for (int col = 0; col < 4; ++col) h(c, col) = cells[c][col];
    Kokkos::deep_copy(pr.cells, h);
    pr.values = RealView2("probe_values", cells.size(), num_fields_);
  }
}

void LinePlotProbes::sample(long step, double time, const CellSampler& sampler) {
  const int nf = num_fields_;
  for (auto& pr : probes_) {
    if (step % pr.spec.every != 0) continue;
    sampler(pr.cells, pr.values);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), pr.values);
    std::vector<double> mine(size_t(pr.spec.points) * nf, 0.0), all(mine.size(), 0.0);
    for (size_t c = 0; c < pr.point_of_cell.size(); ++c)
      for (int f = 0; f < nf; ++f) mine[pr.point_of_cell[c] * nf + f] = h(c, f);
    MPI_Reduce(mine.data(), all.data(), int(all.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    if (!pr.csv->writer()) continue;
    auto& out = pr.csv->row();
    for (int n = 0; n < pr.spec.points; ++n) {
      out << step << "," << time << "," << pr.s[n] << "," << pr.x[0][n] << "," << pr.x[1][n] << "," << pr.x[2][n];
      for (int f = 0; f < nf; ++f) out << "," << all[n * nf + f];
      out << "\n";
    }
    pr.csv->flush();
  }
}

}  // namespace pbxshock
