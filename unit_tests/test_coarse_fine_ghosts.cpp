// Coarse-fine ghost cells on a refined forest (src/mesh/halo_plan.cpp, kernels/ghost/
// ghost_fill.cpp). A linear field f = a + b x + c y (+ d z) must come back exactly in every
// ghost cell whose sources lie in the domain, whatever the entry kind: a same-level copy, the
// restriction of a finer neighbour (on this rank, or by the sender on another), or the
// prolongation of a coarser one from the coarse buffer (itself copied and restricted). Exact,
// because the mean of the children of a linear field is its value at the parent's centre, and
// both prolongations (central, and limited, which equals it on a linear field) take the
// field's gradient and a zero cross term (kernels/amr/coarse_fine_ops.hpp). Runs on 1 rank in the suites and on 2 in
// mpi2.physics_tests; every rank's counts are summed onto rank 0, which prints. Last, the
// same mesh redistributed over the ranks (mesh/pack_redistribution.hpp): the patches arrive
// with their data, and the rebuilt halo plan fills the ghosts as exactly. A pack of bit flags
// (the bond state) crosses coarse-fine faces as whole bits: ORed and copied.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>

#include "core/error.hpp"
#include "core/variables.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/mesh.hpp"
#include "mesh/pack_redistribution.hpp"
#include "mesh/weighted_partition.hpp"
#include "gas_box.hpp"
#include "reacting_state.hpp"
#include "refined_forests.hpp"

using namespace pbxshock;
using testing_helpers::refined_forest;
using testing_helpers::unit_box;
using testing_helpers::world_rank;
using testing_helpers::world_size;

namespace {

long sum_over_ranks(long x) {
  long total = 0;
  MPI_Allreduce(&x, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

// A different linear field per variable, of order 1 to 10 on the unit box.
double linear_field(int v, const double x[3]) { return 1.0 + v + (0.5 + v) * x[0] + (2.0 - 0.1 * v) * x[1] - 0.7 * x[2]; }

struct GhostCheck {
  long checked = 0, wrong = 0, unfilled = 0;
  double worst = 0;
};

using Field = std::function<double(int v, const double x[3])>;

// Fills the interiors of an nv-variable pack with `field`, exchanges, and compares every
// ghost cell: filled at all, and exact where its sources lie in the domain (at least 4 of its
// patch's cells from every side but the `wall` side (-1: none), whose mirror images the field
// matches: a prolonged cell reads coarse cells up to 3 away).
GhostCheck check_ghosts(Mesh& mesh, int nv, const Field& field = linear_field, int wall = -1) {
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  Pack5 u("u", np, nv, s.total(2), s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(u);
  const double sentinel = -1e300;
  auto centre = [&](int lp, int k, int j, int i, double x[3]) {
    const PatchGeometry& g = mesh.geometry(lp);
    const int idx[3] = {i, j, k};
    for (int d = 0; d < 3; ++d) x[d] = d < s.dim ? g.x0[d] + (idx[d] - s.ng[d] + 0.5) * g.dx[d] : 0.0;
  };
  auto interior = [&](int k, int j, int i) {
    const int idx[3] = {i, j, k};
    for (int d = 0; d < 3; ++d)
      if (idx[d] < s.begin(d) || idx[d] >= s.end(d)) return false;
    return true;
  };
  for (int lp = 0; lp < np; ++lp)
    for (int k = 0; k < s.total(2); ++k)
      for (int j = 0; j < s.total(1); ++j)
        for (int i = 0; i < s.total(0); ++i) {
          double x[3];
          centre(lp, k, j, i, x);
          for (int v = 0; v < nv; ++v) h(lp, v, k, j, i) = interior(k, j, i) ? field(v, x) : sentinel;
        }
  Kokkos::deep_copy(u, h);
  exchange_halos(mesh.halo(), u);
  Kokkos::deep_copy(h, u);
  GhostCheck c;
  for (int lp = 0; lp < np; ++lp)
    for (int k = 0; k < s.total(2); ++k)
      for (int j = 0; j < s.total(1); ++j)
        for (int i = 0; i < s.total(0); ++i) {
          if (interior(k, j, i)) continue;
          double x[3];
          centre(lp, k, j, i, x);
          bool deep_inside = true;
          for (int d = 0; d < s.dim; ++d) {
            const double margin = 4 * mesh.geometry(lp).dx[d];
            deep_inside = deep_inside && (x[d] > margin || wall == 2 * d) && (x[d] < 1.0 - margin || wall == 2 * d + 1);
          }
          for (int v = 0; v < nv; ++v) {
            if (h(lp, v, k, j, i) == sentinel) ++c.unfilled;
            if (!deep_inside) continue;
            ++c.checked;
            const double err = std::fabs(h(lp, v, k, j, i) - field(v, x));
            c.worst = std::max(c.worst, err);
            // Values of order 10 through a handful of additions: a few ulps.
            if (err > 1e-13) ++c.wrong;
          }
        }
  return c;
}

// How many entries of each kind this rank's plan holds.
struct EntryKinds {
  long copies = 0, restrictions = 0, coarse_buffer = 0, prolongations = 0, remote = 0, sent_restricted = 0;
};

EntryKinds entry_kinds(const HaloPlan& plan) {
  EntryKinds k;
  auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.map.entries);
  for (long n = 0; n < long(e.extent(0)); ++n) {
    const int ops = e(n, ghost_col::ops);
    if (ops & ghost_op::to_coarse_buffer) ++k.coarse_buffer;
    else if (ops & ghost_op::restrict_source) ++k.restrictions;
    else ++k.copies;
    if (e(n, ghost_col::src_patch) == remote_source) ++k.remote;
  }
  k.prolongations = long(plan.map.prolongations.extent(0));
  auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plan.send_entries);
  for (long n = 0; n < long(s.extent(0)); ++n) k.sent_restricted += s(n, 2) != 0;
  return k;
}

void expect_exact_everywhere(Mesh& mesh, int nv, const Field& field = linear_field, int wall = -1) {
  const GhostCheck c = check_ghosts(mesh, nv, field, wall);
  EXPECT_EQ(sum_over_ranks(c.unfilled), 0) << "ghost values never written";
  EXPECT_GT(sum_over_ranks(c.checked), 0);
  EXPECT_EQ(sum_over_ranks(c.wrong), 0) << "worst error on this rank " << c.worst;
}

void expect_every_kind(const Mesh& mesh) {
  int nranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  const EntryKinds k = entry_kinds(const_cast<Mesh&>(mesh).halo());
  EXPECT_GT(sum_over_ranks(k.copies), 0);
  EXPECT_GT(sum_over_ranks(k.restrictions), 0);
  EXPECT_GT(sum_over_ranks(k.coarse_buffer), 0);
  EXPECT_GT(sum_over_ranks(k.prolongations), 0);
  if (nranks > 1) {
    EXPECT_GT(sum_over_ranks(k.remote), 0);
    EXPECT_GT(sum_over_ranks(k.sent_restricted), 0) << "no rank restricted on the sender";
  }
}

}  // namespace

TEST(CoarseFineGhosts, LinearFieldIsExactForEveryEntryKindIn2D) {
  const int rank = world_rank(), nranks = world_size();
  // 4 x 4 root patches of 8 x 8 cells; the middle 2 x 2 refined, and one quarter of that
  // again: three levels, with coarse-fine faces and corners on every side of the middle.
  const MeshSpec spec = unit_box(2, 4, 8);
  ReplicatedForest tree = refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625);
  ASSERT_TRUE(tree.is_balanced());
  int levels[3] = {0, 0, 0};
  for (int g = 0; g < tree.size(); ++g) ++levels[tree.leaf(g).level];
  ASSERT_GT(levels[2], 0);
  const VarLayout state = make_layout(2, 1, true);  // a solid's state: stresses flip at walls
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, state, tree);
  expect_every_kind(mesh);
  // A state (minmod slopes) and a levelset-like scalar (central slopes).
  expect_exact_everywhere(mesh, state.nvar);
  expect_exact_everywhere(mesh, 1);
}

TEST(CoarseFineGhosts, DeepGhostBandOfTheGhostFluidMethodIsExactToo) {
  // Six ghost layers (the ghost-fluid mesh's) on patches of 12, the narrowest a refined mesh
  // allows: the prolonged band reaches 3 coarse cells out, and the layers beyond the stencil
  // come after it in the map.
  const int rank = world_rank(), nranks = world_size();
  MeshSpec spec = unit_box(2, 4, 12);
  spec.ghost_layers = 6;
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, VarLayout(), refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625));
  expect_every_kind(mesh);
  expect_exact_everywhere(mesh, cons::count);
  EXPECT_LT(mesh.halo().map.stencil_prolongations, long(mesh.halo().map.prolongations.extent(0)));
}

TEST(CoarseFineGhosts, ProlongationGroupsHoldOneParentsGhostCellsEach) {
  // The fill prolongs a group of rows at a time from one stencil (ghost_map.hpp), so every row
  // of a group must share the patch, the parent and its neighbours' slots, and a group must not
  // straddle the stencil layers' rows and the deeper ones. Six ghost layers and the default
  // outflow sides, with the refinement reaching the domain's edges: each zero-gradient side
  // maps all six layers beyond it onto one child, so some parents serve more rows than a
  // group holds and are split.
  const int rank = world_rank(), nranks = world_size();
  MeshSpec spec = unit_box(2, 4, 12);
  spec.ghost_layers = 6;
  const ReplicatedForest tree = refined_forest(2, 4, 0.0, 0.5, 0.0, 0.25);
  ASSERT_TRUE(tree.is_balanced());
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, VarLayout(), tree);
  const GhostMap& map = mesh.halo().map;
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), map.prolongations);
  auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), map.prolongation_groups);
  const long rows = long(p.extent(0)), groups = long(g.extent(0));
  long bad = 0, split = 0, shared = 0;
  std::map<std::pair<bool, int>, int> groups_of_parent;  // (deeper layers, parent slot)
  for (long n = 0; n < groups; ++n) {
    const long first = g(n), end = n + 1 < groups ? g(n + 1) : rows;
    bad += end <= first || end - first > prolongation_group_rows;
    bad += (n < map.stencil_prolongation_groups) != (first < map.stencil_prolongations);
    bad += (n < map.stencil_prolongation_groups) != (end <= map.stencil_prolongations);
    for (long r = first + 1; r < end; ++r)
      for (int c = 0; c < prolong_col::count; ++c)
        if (c != prolong_col::dst_cell && c != prolong_col::child && c != prolong_col::ops) bad += p(r, c) != p(first, c);
    shared += end - first > 1;
    if (++groups_of_parent[{first >= map.stencil_prolongations, p(first, prolong_col::parent)}] > 1) {
      ++split;  // a parent's rows continue here only after a full group
      bad += g(n) - g(n - 1) != prolongation_group_rows || p(first - 1, prolong_col::parent) != p(first, prolong_col::parent);
    }
  }
  bad += rows > 0 && (groups == 0 || g(0) != 0);
  EXPECT_EQ(sum_over_ranks(bad), 0);
  EXPECT_GT(sum_over_ranks(shared), 0) << "no group shares its stencil";
  EXPECT_GT(sum_over_ranks(split), 0) << "no parent served more rows than a group holds";
  expect_every_kind(mesh);
}

TEST(CoarseFineGhosts, LinearFieldIsExactForEveryEntryKindIn3D) {
  const int rank = world_rank(), nranks = world_size();
  // 4^3 root patches of 6^3 cells; the middle 2^3 refined once (two levels).
  const MeshSpec spec = unit_box(3, 4, 6);
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, VarLayout(), refined_forest(3, 4, 0.25, 0.75, 2.0, 2.0));
  expect_every_kind(mesh);
  expect_exact_everywhere(mesh, cons::count);
}

TEST(CoarseFineGhosts, RefinedMeshRefusesPatchesNarrowerThanTwoGhostBands) {
  // 8 cells with the ghost-fluid method's 6 layers: a root patch's ghosts would reach past a
  // finer neighbour into leaves two levels finer. And an odd count has no children.
  MeshSpec spec = unit_box(2, 4, 8);
  spec.ghost_layers = 6;
  ReplicatedForest tree(2, {4, 4, 1}, {false, false, false}, 1);
  EXPECT_THROW(Mesh(spec, BoundaryConditions(), 0, 1, VarLayout(), tree), InputError);
  spec.ghost_layers = 0;
  EXPECT_NO_THROW(Mesh(spec, BoundaryConditions(), 0, 1, VarLayout(), tree));
  spec.cells = {28, 28, 1};
  spec.patch_cells = {7, 7, 1};
  EXPECT_THROW(Mesh(spec, BoundaryConditions(), 0, 1, VarLayout(), tree), InputError);
}

TEST(CoarseFineGhosts, CoarseBufferTakesTheWallsMirrorImage) {
  // A reflecting wall at x = 0 cuts through the refined region, so the coarse buffers of the
  // fine patches on the wall hold mirrored cells (momentum and shear flipped). Fields whose
  // mirror image is themselves: a + c y for the variables a wall keeps, b x for the two it
  // flips (x momentum, xy shear). Every ghost cell then comes back exact up to the wall.
  const int rank = world_rank(), nranks = world_size();
  const MeshSpec spec = unit_box(2, 4, 8);
  BoundaryConditions bc;
  bc.kind[0] = BoundaryKind::reflecting;
  const VarLayout state = make_layout(2, 1, false);
  ReplicatedForest tree(2, {4, 4, 1}, {false, false, false}, 1);
  std::vector<int> flags(tree.size(), 0);
  for (int g = 0; g < tree.size(); ++g) flags[g] = tree.leaf(g).lx[0] < 2 && tree.leaf(g).lx[1] >= 1 && tree.leaf(g).lx[1] < 3;
  tree.adapt(flags);
  Mesh mesh(spec, bc, rank, nranks, state, tree);
  expect_every_kind(mesh);
  const int flipped[2] = {cons::momentum(0), state.stress(0, 3)};
  auto mirror_symmetric = [&](int v, const double x[3]) {
    return v == flipped[0] || v == flipped[1] ? (1.5 + v) * x[0] : 1.0 + v + (2.0 - 0.1 * v) * x[1];
  };
  expect_exact_everywhere(mesh, state.nvar, mirror_symmetric, 0);
}

namespace {
// A value that names its patch, variable and cell, so a patch that arrives in the wrong
// place, or scrambled, shows.
double tag(int gid, int v, long cell) { return 1e7 * gid + 1e4 * v + double(cell); }

// How many values of `u` (over the mesh's local patches) differ from their tags, on every rank.
long wrong_tags_everywhere(const Mesh& mesh, const Pack5& u) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  long bad = long(u.extent(0)) != mesh.num_local() ? 1000000 : 0;
  const long cells = long(u.extent(2) * u.extent(3) * u.extent(4));
  for (int lp = 0; bad == 0 && lp < mesh.num_local(); ++lp)
    for (int v = 0; v < int(u.extent(1)); ++v)
      for (long c = 0; c < cells; ++c) bad += h.data()[(long(lp) * u.extent(1) + v) * cells + c] != tag(mesh.local_gids()[lp], v, c);
  return sum_over_ranks(bad);
}

Pack5 tagged_pack(const Mesh& mesh, int nv) {
  const PatchShape& s = mesh.shape();
  Pack5 u("tagged", mesh.num_local(), nv, s.total(2), s.total(1), s.total(0));
  auto h = Kokkos::create_mirror_view(u);
  const long cells = long(s.total_cells());
  for (int lp = 0; lp < mesh.num_local(); ++lp)
    for (int v = 0; v < nv; ++v)
      for (long c = 0; c < cells; ++c) h.data()[(long(lp) * nv + v) * cells + c] = tag(mesh.local_gids()[lp], v, c);
  Kokkos::deep_copy(u, h);
  return u;
}
}  // namespace

TEST(Redistribution, PatchesMoveWithTheirDataAndTheHaloPlanFollows) {
  const int rank = world_rank(), nranks = world_size();
  const MeshSpec spec = unit_box(2, 4, 8);
  const VarLayout state = make_layout(2, 1, true);
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, state, refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625));
  const int n = mesh.tree().size();
  // Weights as a measured cost would give them (the same on every rank), then everything on
  // the last rank, which leaves the others empty.
  std::vector<double> weights(n);
  std::mt19937 rng(11);
  std::lognormal_distribution<double> cost(0.0, 1.0);
  for (double& w : weights) w = cost(rng);
  std::vector<int> all_on_last(nranks + 1, 0);
  all_on_last.back() = n;
  for (const std::vector<int>& partition : {partition_by_weight(weights, nranks), all_on_last}) {
    Pack5 state_pack = tagged_pack(mesh, state.nvar), scalar_pack = tagged_pack(mesh, 1);
    redistribute_patches(mesh, partition, {&state_pack, &scalar_pack});
    EXPECT_EQ(mesh.partition(), partition);
    ASSERT_EQ(mesh.num_local(), partition[rank + 1] - partition[rank]);
    EXPECT_EQ(wrong_tags_everywhere(mesh, state_pack), 0);
    EXPECT_EQ(wrong_tags_everywhere(mesh, scalar_pack), 0);
    // The geometry follows the patches, and the rebuilt plan fills their ghosts.
    for (int lp = 0; lp < mesh.num_local(); ++lp) {
      const LogicalLocation& loc = mesh.tree().leaf(mesh.local_gids()[lp]);
      EXPECT_DOUBLE_EQ(mesh.geometry(lp).dx[0], 1.0 / double(32 << loc.level));
      EXPECT_DOUBLE_EQ(mesh.geometry(lp).x0[1], loc.lx[1] * 8.0 / double(32 << loc.level));
    }
    expect_exact_everywhere(mesh, state.nvar);
  }
}

TEST(CoarseFineGhosts, LevelsetsProlongUnlimitedStatesLimited) {
  // A narrow peak, exp(-r^2 / w^2) with w two coarse cells, whose top lies in the coarse cell
  // beside the coarse-fine face x = 0.25, a quarter of a cell off its centre, through a state
  // pack (density) and a scalar pack (a levelset's). Where a ghost cell is copied or
  // restricted the two packs agree bit for bit. Where it is prolonged from the peak's cell,
  // the scalar's central children rise above every interior cell (the slopes point up the
  // peak), while the state's limited children stay at or below the largest interior value.
  const int rank = world_rank(), nranks = world_size();
  const MeshSpec spec = unit_box(2, 4, 8);
  Mesh mesh(spec, BoundaryConditions(), rank, nranks, VarLayout(), refined_forest(2, 4, 0.25, 0.75, 2.0, 2.0));
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  auto field = [&](int lp, int j, int i) {
    const PatchGeometry& g = mesh.geometry(lp);
    const double x = g.centre(0, i - s.ng[0]), y = g.centre(1, j - s.ng[1]);
    const double hc = 1.0 / 32, x0 = 0.25 - hc / 2 + hc / 4, y0 = 0.5 + hc / 2 + hc / 4, w = 2 * hc;
    return std::exp(-((x - x0) * (x - x0) + (y - y0) * (y - y0)) / (w * w));
  };
  Pack5 state("state", np, cons::count, 1, s.total(1), s.total(0)), scalar("scalar", np, 1, 1, s.total(1), s.total(0));
  auto hs = Kokkos::create_mirror_view(state);
  auto hl = Kokkos::create_mirror_view(scalar);
  for (int lp = 0; lp < np; ++lp)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        // A state the fill passes through unchanged (no walls): density the field, at rest.
        hs(lp, cons::density, 0, j, i) = field(lp, j, i);
        hs(lp, cons::energy, 0, j, i) = 1.0;
        hl(lp, 0, 0, j, i) = field(lp, j, i);
      }
  Kokkos::deep_copy(state, hs);
  Kokkos::deep_copy(scalar, hl);
  exchange_halos(mesh.halo(), state);
  exchange_halos(mesh.halo(), scalar);
  Kokkos::deep_copy(hs, state);
  Kokkos::deep_copy(hl, scalar);
  // Which ghost cells are prolonged, from the plan.
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.halo().map.prolongations);
  std::vector<std::vector<bool>> prolonged(np, std::vector<bool>(s.total_cells(), false));
  for (long n = 0; n < long(p.extent(0)); ++n) prolonged[p(n, prolong_col::dst_patch)][p(n, prolong_col::dst_cell)] = true;
  long copies_differ = 0, checked = 0;
  double interior_max = 0, state_max = 0, scalar_max = 0;  // over the prolonged ghosts
  for (int lp = 0; lp < np; ++lp)
    for (int j = 0; j < s.total(1); ++j)
      for (int i = 0; i < s.total(0); ++i) {
        const bool ghost = i < s.begin(0) || i >= s.end(0) || j < s.begin(1) || j >= s.end(1);
        const double a = hs(lp, cons::density, 0, j, i), b = hl(lp, 0, 0, j, i);
        if (!ghost) {
          interior_max = std::max(interior_max, a);
          continue;
        }
        if (!prolonged[lp][j * s.total(0) + i]) {
          copies_differ += a != b;
          continue;
        }
        ++checked;
        state_max = std::max(state_max, a);
        scalar_max = std::max(scalar_max, b);
      }
  double most[3] = {interior_max, state_max, scalar_max};
  MPI_Allreduce(MPI_IN_PLACE, most, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(sum_over_ranks(copies_differ), 0);
  EXPECT_GT(sum_over_ranks(checked), 0);
  EXPECT_LE(most[1], most[0]) << "a limited prolongation made a new maximum";
  EXPECT_GT(most[2], most[0]) << "the central prolongation did not overshoot the peak: the test does not tell them apart";
  if (world_rank() == 0)
    std::printf("peak %.6f: largest prolonged state %.6f, scalar %.6f\n", most[0], most[1], most[2]);
}

TEST(CoarseFineGhosts, ProlongedGhostsOfAReactingStateKeepTheirMassFractionsSummingToOne) {
  // A state with 4 species (rho Y_i, variables 5 to 8) on the refined forest above, random
  // in every interior cell with mass fractions summing to 1. The ghost prolongation ties rho
  // and the rho Y_i to one limiter factor when the fill's layout names the species
  // (coarse_fine_ops.hpp), so every prolonged ghost cell's fractions sum to 1 within 1e-14
  // relative (a few operations on values of order 1). Filled in the same layout with the
  // species not named, the same cells break the sum by more than 1e-4: the tie does it.
  const VarLayout layout = make_layout(2, 0, true);
  Mesh mesh(unit_box(2, 4, 8), BoundaryConditions(), world_rank(), world_size(), layout,
            refined_forest(2, 4, 0.25, 0.75, 2.0, 2.0));
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local();
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.halo().map.prolongations);
  auto worst_prolonged = [&](const VarLayout& fill_layout) {
    Pack5 u("reacting", np, layout.nvar, 1, s.total(1), s.total(0));
    testing_helpers::set_random_reacting_state(mesh, u, layout, 77);
    exchange_halos(mesh.halo(), u, fill_layout);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    double worst = 0;
    long checked = 0;
    for (long n = 0; n < long(p.extent(0)); ++n) {
      const int lp = p(n, prolong_col::dst_patch);
      const long cell = p(n, prolong_col::dst_cell);
      const int i = int(cell % s.total(0)), j = int(cell / s.total(0));
      worst = std::max(worst, testing_helpers::fraction_sum_error(h, layout, lp, 0, j, i));
      ++checked;
    }
    EXPECT_GT(sum_over_ranks(checked), 0);
    return testing_helpers::max_over_ranks(worst);
  };
  VarLayout untied = layout;
  untied.species0 = -1;
  EXPECT_LT(worst_prolonged(layout), 1e-14);
  EXPECT_GT(worst_prolonged(untied), 1e-4);
}

TEST(CoarseFineGhosts, BitFlagsAreOredAcrossAFinerFaceAndCopiedFromACoarserOne) {
  // The ghost-fluid bond state (exchange_bit_flags): a pack of whole bits. On the three-level
  // forest above, each finest-level cell (I, J) (spacing 1/128) holds a few sparse bits, and
  // every interior cell of a coarser leaf the OR of the finest cells it covers. Then, exactly:
  // - a ghost copied on its own level, or restricted from a finer neighbour (OR of the
  //   children), holds the OR over its own cell;
  // - a ghost prolonged from a coarser neighbour holds its parent's bits, the OR over the
  //   parent's cell (bit flags are not interpolated).
  // The same pack through exchange_halos (mean and central slopes) breaks both kinds (its
  // copies alone stay whole): fractions.
  const int rank = world_rank(), nranks = world_size();
  Mesh mesh(unit_box(2, 4, 8), BoundaryConditions(), rank, nranks, VarLayout(),
            refined_forest(2, 4, 0.25, 0.75, 0.5, 0.625));
  const PatchShape& s = mesh.shape();
  const int np = mesh.num_local(), finest = 128;
  auto finest_bits = [](long I, long J) {
    return (I * 7 + J * 13) % 11 < 3 ? 1L << ((I + 2 * J) % 3) : 0L;
  };
  // The OR over the finest cells of the cell of spacing h that contains (x, y).
  auto bits_of_cell = [&](double x, double y, double h) {
    const long per = std::lround(h * finest), i = long(std::floor(x / h)), j = long(std::floor(y / h));
    long bits = 0;
    for (long J = j * per; J < (j + 1) * per; ++J)
      for (long I = i * per; I < (i + 1) * per; ++I) bits |= finest_bits(I, J);
    return double(bits);
  };
  auto centre = [&](int lp, int j, int i, double* x, double* y) {
    const PatchGeometry& g = mesh.geometry(lp);
    *x = g.centre(0, i - s.ng[0]);
    *y = g.centre(1, j - s.ng[1]);
  };
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.halo().map.prolongations);
  std::vector<std::vector<bool>> prolonged(np, std::vector<bool>(s.total_cells(), false));
  for (long n = 0; n < long(p.extent(0)); ++n) prolonged[p(n, prolong_col::dst_patch)][p(n, prolong_col::dst_cell)] = true;
  struct Count {
    long copied = 0, prolonged = 0, wrong_copied = 0, wrong_prolonged = 0;  // copied: or restricted
  };
  auto exchange_and_check = [&](bool as_bits) {
    Pack5 bits("bond_bits", np, 1, 1, s.total(1), s.total(0));
    auto h = Kokkos::create_mirror_view(bits);
    for (int lp = 0; lp < np; ++lp)
      for (int j = 0; j < s.total(1); ++j)
        for (int i = 0; i < s.total(0); ++i) {
          double x, y;
          centre(lp, j, i, &x, &y);
          const bool ghost = i < s.begin(0) || i >= s.end(0) || j < s.begin(1) || j >= s.end(1);
          h(lp, 0, 0, j, i) = ghost ? -1.0 : bits_of_cell(x, y, mesh.geometry(lp).dx[0]);
        }
    Kokkos::deep_copy(bits, h);
    if (as_bits) exchange_bit_flags(mesh.halo(), bits);
    else exchange_halos(mesh.halo(), bits);
    Kokkos::deep_copy(h, bits);
    Count c;
    for (int lp = 0; lp < np; ++lp)
      for (int j = 0; j < s.total(1); ++j)
        for (int i = 0; i < s.total(0); ++i) {
          const bool ghost = i < s.begin(0) || i >= s.end(0) || j < s.begin(1) || j >= s.end(1);
          double x, y;
          centre(lp, j, i, &x, &y);
          if (!ghost || x < 0 || x > 1 || y < 0 || y > 1) continue;  // outside: the outflow copy
          const bool from_coarser = prolonged[lp][j * s.total(0) + i];
          const double dx = mesh.geometry(lp).dx[0];
          const double expected = bits_of_cell(x, y, from_coarser ? 2 * dx : dx);
          ++(from_coarser ? c.prolonged : c.copied);
          (from_coarser ? c.wrong_prolonged : c.wrong_copied) += h(lp, 0, 0, j, i) != expected;
        }
    return Count{sum_over_ranks(c.copied), sum_over_ranks(c.prolonged), sum_over_ranks(c.wrong_copied),
                 sum_over_ranks(c.wrong_prolonged)};
  };
  expect_every_kind(mesh);  // restrictions on this rank, and on 2 ranks by the sender
  const Count as_bits = exchange_and_check(true), as_field = exchange_and_check(false);
  EXPECT_GT(as_bits.copied, 0);
  EXPECT_GT(as_bits.prolonged, 0);
  EXPECT_EQ(as_bits.wrong_copied, 0) << "of " << as_bits.copied << " copied or restricted ghosts";
  EXPECT_EQ(as_bits.wrong_prolonged, 0) << "of " << as_bits.prolonged << " prolonged ghosts";
  EXPECT_GT(as_field.wrong_copied, 0) << "a mean of the children should break the restricted bits";
  EXPECT_GT(as_field.wrong_prolonged, as_bits.prolonged / 4) << "a central slope should break the prolonged bits";
  if (world_rank() == 0)
    std::printf("bits: %ld copied or restricted, %ld prolonged; as a field %ld and %ld wrong\n", as_bits.copied,
                as_bits.prolonged, as_field.wrong_copied, as_field.wrong_prolonged);
}
