// Mesh partition and halo-plan unit tests, against counts and indices worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/variables.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/mesh.hpp"
#include "mesh/weighted_partition.hpp"

using namespace pbxshock;

namespace {

// A 2D mesh of cells_x x cells_y cells in square patches of `patch` cells.
MeshSpec mesh_2d(long cells_x, long cells_y, int patch) {
  MeshSpec m;
  m.dim = 2;
  m.cells = {cells_x, cells_y, 1};
  m.patch_cells = {patch, patch, 1};
  return m;
}

}  // namespace

TEST(Mesh, PatchesSplitOverRanksInMortonBlocks) {
  // 4 x 2 patches over 3 ranks: gids follow the Z curve, (0,0) (1,0) (0,1) (1,1) (2,0) (3,0)
  // (2,1) (3,1), and rank r owns gids floor(g * 3 / 8) == r: 0-2, 3-5, 6-7.
  MeshSpec m = mesh_2d(16, 8, 4);
  BoundaryConditions bc;
  const long z_order[8][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {3, 0}, {2, 1}, {3, 1}};
  const std::vector<int> first{0, 3, 6, 8};
  for (int rank = 0; rank < 3; ++rank) {
    Mesh mesh(m, bc, rank, 3);
    EXPECT_EQ(mesh.partition(), first);
    ASSERT_EQ(mesh.num_local(), first[rank + 1] - first[rank]);
    for (int lp = 0; lp < mesh.num_local(); ++lp) {
      const int gid = mesh.local_gids()[lp];
      EXPECT_EQ(gid, first[rank] + lp);
      EXPECT_EQ(owner_of(mesh.partition(), gid), rank);
      EXPECT_EQ(mesh.tree().leaf(gid).lx[0], z_order[gid][0]);
      EXPECT_EQ(mesh.tree().leaf(gid).lx[1], z_order[gid][1]);
      EXPECT_DOUBLE_EQ(mesh.geometry(lp).x0[0], z_order[gid][0] * 0.25);  // 4 of 16 cells on [0, 1]
      EXPECT_DOUBLE_EQ(mesh.geometry(lp).x0[1], z_order[gid][1] * 0.5);
    }
  }
}

TEST(HaloPlan, EveryGhostCellOnceWithTheRightOps) {
  // 2 x 2 patches of 4 x 4 cells, 3 ghosts: each patch has 10 x 10 - 4 x 4 = 84 ghost cells.
  MeshSpec m = mesh_2d(8, 8, 4);
  BoundaryConditions bc;
  bc.kind[0] = BoundaryKind::reflecting;  // x_low
  bc.kind[3] = BoundaryKind::piston;      // y_high
  bc.piston_speed[3] = 7.0;
  Mesh mesh(m, bc, 0, 1);
  const HaloPlan& plan = mesh.halo();
  ASSERT_EQ(plan.map.size(), 4 * 84);
  EXPECT_TRUE(plan.sends.empty());
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.map.entries);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.map.side_velocity);
  EXPECT_DOUBLE_EQ(v(3), -7.0);  // a high side drives material in the -y direction
  const int nx = 10;
  std::set<std::pair<int, int>> seen;
  int flipped = 0, pushed = 0;
  for (long n = 0; n < plan.map.size(); ++n) {
    EXPECT_TRUE(seen.insert({e(n, ghost_col::dst_patch), e(n, ghost_col::dst_cell)}).second) << "ghost cell filled twice";
    const int ops = e(n, ghost_col::ops);
    flipped += (ops & ghost_op::flip_x) != 0;
    pushed += ((ops & ghost_op::piston_mask) >> ghost_op::piston_shift) == 4;  // side 3 + 1
    // The source of a ghost cell is never a ghost cell itself.
    const int sc = e(n, ghost_col::src_cell), si = sc % nx, sj = sc / nx;
    EXPECT_TRUE(si >= 3 && si < 7 && sj >= 3 && sj < 7) << "source (" << si << "," << sj << ") is not interior";
  }
  // Reflecting x_low: patches 0 and 2, 3 ghost columns x 10 rows each.
  EXPECT_EQ(flipped, 2 * 3 * 10);
  EXPECT_EQ(pushed, 2 * 3 * 10);
  // The mirror of ghost column i = 2 (first outside) is interior column 3 of the same row.
  for (long n = 0; n < plan.map.size(); ++n) {
    if (e(n, ghost_col::dst_patch) != 0 || !(e(n, ghost_col::ops) & ghost_op::flip_x)) continue;
    const int dc = e(n, ghost_col::dst_cell), di = dc % nx, dj = dc / nx;
    if (dj < 3 || dj >= 7) continue;
    EXPECT_EQ(e(n, ghost_col::src_patch), 0);
    EXPECT_EQ(e(n, ghost_col::src_cell), dj * nx + (5 - di));
  }
}

TEST(HaloPlan, StencilLayersFillFirstAndAlone) {
  // 2 x 2 periodic patches of 8 x 8 cells with the ghost-fluid method's 6 ghost layers: each
  // patch has 20 x 20 - 8 x 8 = 336 ghost cells, 14 x 14 - 8 x 8 = 132 of them within 3 of
  // the interior (the stencil layers; corners by the larger of the two distances).
  MeshSpec m = mesh_2d(16, 16, 8);
  m.ghost_layers = 6;
  BoundaryConditions bc;
  for (int side = 0; side < 4; ++side) bc.kind[side] = BoundaryKind::periodic;
  Mesh mesh(m, bc, 0, 1);
  HaloPlan& plan = mesh.halo();
  const PatchShape& s = mesh.shape();
  ASSERT_EQ(plan.map.size(), 4 * 336);
  ASSERT_EQ(plan.map.size(GhostLayers::stencil), 4 * 132);
  ASSERT_EQ(plan.map.size(GhostLayers::all), plan.map.size());
  const int nx = s.total(0);
  auto layer_of = [&](int cell) {
    const int i = cell % nx, j = cell / nx;
    const int li = i < s.begin(0) ? s.begin(0) - i : i >= s.end(0) ? i - s.end(0) + 1 : 0;
    const int lj = j < s.begin(1) ? s.begin(1) - j : j >= s.end(1) ? j - s.end(1) + 1 : 0;
    return std::max(li, lj);
  };
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.map.entries);
  for (long n = 0; n < plan.map.size(); ++n) {
    const int layer = layer_of(e(n, ghost_col::dst_cell));
    if (n < plan.map.stencil_entries) EXPECT_LE(layer, 3) << "entry " << n;
    else EXPECT_GT(layer, 3) << "entry " << n;
  }
  // A field of the global cell: a stencil fill writes exactly the stencil layers' ghosts (the
  // others keep a marker), a full fill every ghost, each with its periodic source's value.
  const int np = mesh.num_local();
  Pack5 u("u", np, 1, 1, s.total(1), nx);
  auto h = Kokkos::create_mirror_view(u);
  auto value = [&](int p, int j, int i) {
    const auto& loc = mesh.tree().leaf(mesh.local_gids()[p]);
    const int gx = (int(loc.lx[0]) * 8 + i - s.ng[0] + 16) % 16, gy = (int(loc.lx[1]) * 8 + j - s.ng[1] + 16) % 16;
    return double(gx + 100 * gy);
  };
  const double marker = -1;
  auto interior = [&](int j, int i) { return layer_of(j * nx + i) == 0; };
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < nx; ++i) h(p, 0, 0, j, i) = interior(j, i) ? value(p, j, i) : marker;
  Kokkos::deep_copy(u, h);
  exchange_halos(plan, u, GhostLayers::stencil);
  Kokkos::deep_copy(h, u);
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < nx; ++i)
        ASSERT_EQ(h(p, 0, 0, j, i), layer_of(j * nx + i) <= 3 ? value(p, j, i) : marker) << p << " " << j << " " << i;
  // Every layer, but the deeper ones on patch 2 only (the ghost-fluid solver's patches that
  // hold a ghost band): the other patches' deeper layers keep their marker.
  const VarLayout one_value = [] { VarLayout v; v.nvar = 1; return v; }();
  IntView1 deep("deep_patches", np);
  Kokkos::deep_copy(Kokkos::subview(deep, 2), 1);
  exchange_halos(plan, u, one_value, IntView1(), GhostLayers::all, deep);
  Kokkos::deep_copy(h, u);
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < nx; ++i)
        ASSERT_EQ(h(p, 0, 0, j, i), p == 2 || layer_of(j * nx + i) <= 3 ? value(p, j, i) : marker) << p << " " << j << " " << i;
  exchange_halos(plan, u);
  Kokkos::deep_copy(h, u);
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < nx; ++i) ASSERT_EQ(h(p, 0, 0, j, i), value(p, j, i)) << p << " " << j << " " << i;
}
