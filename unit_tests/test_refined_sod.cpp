// Sod's shock tube (Sod, JCP 27 (1978): rho 1, p 1 | rho 0.125, p 0.1, gamma 1.4, at rest)
// along x, along y and along the diagonal on a mesh with a static refined band, against the
// same run on the uniform mesh of the band's spacing and against the exact solution
// (exact_riemann.hpp, Toro ch. 4). Along an axis the tube is 1 long and 1/8 wide, periodic
// across, and the band is the middle half along the tube; along the diagonal the tube is the
// unit square and the band a staircase of patches about the line x + y = 1 (tube_mesh). The
// band is one level finer than the rest (8 cells per patch; dx 1/64 outside, 1/128 in the
// band and on the uniform mesh).
// - At t = 0.12 every wave is inside the band (rarefaction head 0.36, shock 0.71, along the
//   tube's coordinate s, 0.5 at the discontinuity): L1(rho)
//   within 10 % of the uniform run's, as issue 10 asks. The coarse cells still hold the
//   initial states, so only what the band's edges do can make a difference.
// - At t = 0.2 the shock (0.85) has crossed the coarse-fine face at 0.75 (along the diagonal,
//   the staircase between 0.765 and 0.854) into the coarse cells.
//   A spurious reflection off that face would run back into the post-shock plateau behind
//   it; the plateau's largest deviation from the exact state must stay within that of the
//   uniform run plus 1 % of the shock's density jump (0.14), a reflection well below what the
//   eye finds on a plot of the profile.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/variables.hpp"
#include "exact_riemann.hpp"
#include "mesh/mesh.hpp"
#include "mesh/replicated_forest.hpp"
#include "solver/hydro_solver.hpp"

using namespace pbxshock;

namespace {

constexpr double gamma_sod = 1.4;
const exact::State sod_left{1.0, 0.0, 1.0}, sod_right{0.125, 0.0, 0.1};

struct TubeErrors {
  double l1 = 0;              // volume-weighted mean |rho - rho_exact| over the tube
  double plateau = 0;         // largest |rho - rho_exact| in the plateau window
  long cells_in_plateau = 0;  // over every rank
};

// The tube's direction: along x, along y, or along the diagonal (1, 1) of the unit square.
enum class Direction { x, y, diagonal };

// The tube's coordinate s of a point (0.5 at the initial discontinuity) and, for the diagonal,
// its distance eta from the tube's axis (0 along the axes, whose tubes are 1D).
struct TubeFrame {
  Direction direction;
  double s(double x, double y) const {
    if (direction == Direction::x) return x;
    if (direction == Direction::y) return y;
    return 0.5 + (x + y - 1) / std::sqrt(2.0);
  }
  double eta(double x, double y) const { return direction == Direction::diagonal ? (x - y) / std::sqrt(2.0) : 0.0; }
};

// Along an axis: [0, 1] x [0, 1/8] (or its transpose), 8 x 1 root patches, periodic across;
// along the diagonal: [0, 1]^2, 8 x 8 root patches, outflow all round. The refined band: the
// root patches whose centre lies within 0.3 of the discontinuity along the tube, one level
// finer. Along an axis that is [0.25, 0.75); along the diagonal a staircase that holds every
// point within 0.265 of the discontinuity and none beyond 0.354.
std::unique_ptr<Mesh> tube_mesh(Direction direction, bool refined, int rank, int nranks) {
  const bool diagonal = direction == Direction::diagonal;
  const int axis = direction == Direction::y ? 1 : 0, across = 1 - axis, patch = 8;
  const long level_factor = refined ? 1 : 2;  // root patches of the uniform mesh: twice as many
  MeshSpec spec;
  spec.dim = 2;
  spec.patch_cells = {patch, patch, 1};
  spec.cells[axis] = 8 * patch * level_factor;
  spec.cells[across] = (diagonal ? 8 : 1) * patch * level_factor;
  spec.hi[axis] = 1.0;
  spec.hi[across] = diagonal ? 1.0 : 0.125;
  BoundaryConditions bc;
  bc.kind[2 * axis] = bc.kind[2 * axis + 1] = BoundaryKind::outflow;
  bc.kind[2 * across] = bc.kind[2 * across + 1] = diagonal ? BoundaryKind::outflow : BoundaryKind::periodic;
  if (!refined) return std::make_unique<Mesh>(spec, bc, rank, nranks);
  std::array<bool, 3> periodic{false, false, false};
  periodic[across] = !diagonal;
  std::array<long, 3> roots{1, 1, 1};
  roots[axis] = 8;
  roots[across] = diagonal ? 8 : 1;
  ReplicatedForest tree(2, roots, periodic, 1);
  const TubeFrame frame{direction};
  std::vector<int> flags(tree.size(), 0);
  for (int gid = 0; gid < tree.size(); ++gid) {
    const auto& lx = tree.leaf(gid).lx;
    const double x = (lx[0] + 0.5) / roots[0] * spec.hi[0], y = (lx[1] + 0.5) / roots[1] * spec.hi[1];
    flags[gid] = std::fabs(frame.s(x, y) - 0.5) < 0.3 ? 1 : 0;
  }
  tree.adapt(flags);
  return std::make_unique<Mesh>(spec, bc, rank, nranks, VarLayout(), tree);
}

// The tube in `direction` on a refined band (refined) or on the uniform fine mesh, run to
// t_end; errors against the exact solution, the plateau window [p0, p1) along the tube. Along
// the diagonal only the cells with |eta| < 0.2 count: the outflow boundaries, where the
// solution does not depend on x + y alone, disturb it from the corners (0, 1) and (1, 0), at
// |eta| = 0.707, at most at the fastest signal speed (post-shock u + c = 2.19) times 0.2.
TubeErrors run_tube(Direction direction, bool refined, double t_end, double p0, double p1) {
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  const auto mesh = tube_mesh(direction, refined, rank, nranks);
  const TubeFrame frame{direction};
  HydroSolver solver(*mesh, MaterialModel(), SchemeParams(), 0.4);
  const PatchShape& s = mesh->shape();
  auto centre = [&](int lp, int j, int i) {
    const PatchGeometry& g = mesh->geometry(lp);
    return std::array<double, 2>{g.centre(0, i - s.ng[0]), g.centre(1, j - s.ng[1])};
  };
  {
    // Cell averages of the initial state: along the diagonal the discontinuity runs through
    // the centres of one row of cells, corner to corner, which are half of each state.
    auto h = Kokkos::create_mirror_view(solver.conserved());
    for (int lp = 0; lp < mesh->num_local(); ++lp)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const auto [x, y] = centre(lp, j, i);
          const double side = frame.s(x, y) - 0.5;
          const double left = std::fabs(side) < 1e-12 ? 0.5 : side < 0 ? 1.0 : 0.0;
          for (int v = 0; v < cons::count; ++v) h(lp, v, 0, j, i) = 0;
          h(lp, cons::density, 0, j, i) = left * sod_left.rho + (1 - left) * sod_right.rho;
          h(lp, cons::energy, 0, j, i) = (left * sod_left.p + (1 - left) * sod_right.p) / (gamma_sod - 1);
        }
    Kokkos::deep_copy(solver.conserved(), h);
  }
  double t = 0;
  while (t < t_end) {
    const double dt = std::min(solver.stable_dt(), t_end - t);
    solver.step(dt);
    t += dt;
  }
  const exact::RiemannSolution exact_solution(sod_left, sod_right, gamma_sod, 0.0);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.conserved());
  auto vol = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh->cell_volume());
  double sums[3] = {0, 0, 0};  // error x volume, volume, plateau cells
  double plateau = 0;
  for (int lp = 0; lp < mesh->num_local(); ++lp)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        const auto [x, y] = centre(lp, j, i);
        if (std::fabs(frame.eta(x, y)) >= 0.2) continue;
        const double along = frame.s(x, y);
        const double error = std::fabs(h(lp, cons::density, 0, j, i) - exact_solution.sample((along - 0.5) / t).rho);
        sums[0] += error * vol(lp);
        sums[1] += vol(lp);
        if (along >= p0 && along < p1) {
          plateau = std::max(plateau, error);
          sums[2] += 1;
        }
      }
  double totals[3], most = 0;
  MPI_Allreduce(sums, totals, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&plateau, &most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return TubeErrors{totals[0] / totals[1], most, long(totals[2])};
}

void expect_band_matches_uniform(Direction direction) {
  const TubeErrors fine = run_tube(direction, false, 0.12, 0, 0), band = run_tube(direction, true, 0.12, 0, 0);
  ::testing::Test::RecordProperty("l1_uniform", std::to_string(fine.l1));
  ::testing::Test::RecordProperty("l1_band", std::to_string(band.l1));
  EXPECT_LT(band.l1, 1.10 * fine.l1) << "uniform " << fine.l1 << ", band " << band.l1;
  // The plateau between the contact (0.685 at t = 0.2) and the shock (0.850), away from the
  // smear of both.
  const double p0 = 0.72, p1 = 0.80;
  const TubeErrors fine_late = run_tube(direction, false, 0.2, p0, p1), band_late = run_tube(direction, true, 0.2, p0, p1);
  ASSERT_GT(band_late.cells_in_plateau, 0);
  const double jump = 0.26557 - 0.125;  // the shock's density jump (Toro, table 4.2 test 1)
  EXPECT_LT(band_late.plateau, fine_late.plateau + 0.01 * jump)
      << "uniform " << fine_late.plateau << ", band " << band_late.plateau;
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("Sod along %s: L1(rho) at t = 0.12 uniform %.4e, band %.4e (ratio %.3f); plateau deviation at "
              "t = 0.2 uniform %.3e, band %.3e (L1 there uniform %.4e, band %.4e)\n",
              direction == Direction::x ? "x" : direction == Direction::y ? "y" : "the diagonal", fine.l1, band.l1, band.l1 / fine.l1, fine_late.plateau, band_late.plateau, fine_late.l1, band_late.l1);
}

}  // namespace

TEST(RefinedSod, StaticBandAlongXMatchesTheUniformFineRun) { expect_band_matches_uniform(Direction::x); }

TEST(RefinedSod, StaticBandAlongYMatchesTheUniformFineRun) { expect_band_matches_uniform(Direction::y); }

// Along the diagonal the band's edges are staircases of coarse-fine faces at 45 degrees to the
// waves, and the shock crosses them between t = 0.12 and 0.2.
TEST(RefinedSod, StaticBandAlongTheDiagonalMatchesTheUniformFineRun) { expect_band_matches_uniform(Direction::diagonal); }
