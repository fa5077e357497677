// Regridding (src/mesh/regrid.hpp) between solver steps on a periodic box of gas:
// - repeated regrids with random flags keep mass, momentum and energy to 1e-13 of the sum of
//   their magnitudes (issue 10), and the forest is 2:1 balanced after every one;
// - the mesh split over the ranks and the whole mesh on one rank end bit for bit equal across
//   regrids and steps (on 2 ranks in mpi2.physics_tests);
// - refining every patch and coarsening them all back gives the state back to round-off
//   (restriction of prolongation is the identity), also when the refined mesh's rank
//   boundaries cut families in two (the regrid then first moves them onto one rank);
// - refined children of a state with species keep their mass fractions summing to 1, and
//   those beside a wall see the wall flip their own material's shear stresses, those beside
//   a piston their own material's inflow state, and those beside a free surface its release;
// - a linear field stays exactly linear when a patch refines in the same regrid as its coarser
//   neighbour (its parent's coarse-fine ghosts come from that neighbour's old cells).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

#include "gas_box.hpp"
#include "mesh/regrid.hpp"
#include "reacting_state.hpp"

using namespace pbxshock;
using namespace testing_helpers;

namespace {

Pack5 gas_pack(const Mesh& mesh) {
  const PatchShape& s = mesh.shape();
  return Pack5("gas", mesh.num_local(), cons::count, s.total(2), s.total(1), s.total(0));
}

// `steps` solver steps on the pack (a solver is built for each mesh, as a run would rebuild its
// own after a regrid).
void run_steps(Mesh& mesh, Pack5& u, int steps) {
  HydroSolver solver(mesh, MaterialModel(), SchemeParams(), 0.4);
  Kokkos::deep_copy(solver.conserved(), u);
  for (int n = 0; n < steps; ++n) solver.step(solver.stable_dt());
  Kokkos::deep_copy(u, solver.conserved());
}

// Random flags for every gid, the same on every rank (one generator state per round); the
// local ones for this mesh's patches.
std::vector<int> random_local_flags(const Mesh& mesh, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, 9);
  std::vector<int> local;
  for (int g = 0; g < mesh.tree().size(); ++g) {
    const int r = pick(rng);
    const int flag = r < 2 ? 1 : r < 8 ? -1 : 0;
    if (g >= mesh.partition()[mesh.rank()] && g < mesh.partition()[mesh.rank() + 1]) local.push_back(flag);
  }
  return local;
}

// Leaves that touch (faces, edges, corners) differ by at most one level.
long unbalanced_pairs(const Forest& tree) {
  long bad = 0;
  for (int g = 0; g < tree.size(); ++g)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        if (ox == 0 && oy == 0) continue;
        for (int n : tree.neighbours(g, {ox, oy, 0}))
          if (std::abs(tree.leaf(n).level - tree.leaf(g).level) > 1) ++bad;
      }
  return bad;
}

// Calls at(lp, j, i, x) for the first two cell columns of every patch on the domain's low x
// side (the cells a wall or piston there shapes when they are prolonged).
template <class At>
void for_cells_beside_low_x(const Mesh& mesh, const At& at) {
  const PatchShape& f = mesh.shape();
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    const PatchGeometry& g = mesh.geometry(lp);
    if (g.x0[0] != 0.0) continue;
    for (int j = f.begin(1); j < f.end(1); ++j)
      for (int i = f.begin(0); i < f.begin(0) + 2; ++i) at(lp, j, i, g.centre(0, i - f.ng[0]));
  }
}

// A material's ghost rule on `mesh` that only sets its layout (no inflow of its own).
MaterialGhostFill rule_of_layout(const Mesh& mesh, const VarLayout& vars) {
  FluxModel model;
  model.vars = vars;
  return material_ghost_fill(mesh, model);
}

// A 2D mesh of 4 x 4 root patches (8 cells each: h = 1/32) with the sides x = 0 and x = 1
// as `bc` makes them (periodic in y).
std::unique_ptr<Mesh> mesh_walled_in_x(const BoundaryConditions& bc) {
  return std::make_unique<Mesh>(unit_box(2, 4, 8), bc, world_rank(), world_size(), VarLayout(),
                                ReplicatedForest(2, {4, 4, 1}, {false, true, true}, 2));
}

// A gas at rest on the mesh with rho = 1 + x and rho E = 2 in every interior cell.
Pack5 gas_on_a_density_line(const Mesh& mesh) {
  const PatchShape& s = mesh.shape();
  Pack5 u = gas_pack(mesh);
  auto q = Kokkos::create_mirror_view(u);
  for (int lp = 0; lp < mesh.num_local(); ++lp) {
    const PatchGeometry& g = mesh.geometry(lp);
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        q(lp, cons::density, 0, j, i) = 1.0 + g.centre(0, i - s.ng[0]);
        q(lp, cons::energy, 0, j, i) = 2.0;
      }
  }
  Kokkos::deep_copy(u, q);
  return u;
}

std::unique_ptr<Mesh> root_mesh(int rank, int nranks) {
  return std::make_unique<Mesh>(unit_box(2, 4, 8), periodic_everywhere(), rank, nranks, VarLayout(),
                                ReplicatedForest(2, {4, 4, 1}, {true, true, true}, 2));
}

}  // namespace

TEST(Regrid, RepeatedRegridsBetweenStepsConserveToRoundOff) {
  std::unique_ptr<Mesh> mesh = root_mesh(world_rank(), world_size());
  Pack5 u = gas_pack(*mesh);
  set_gas_state(*mesh, u);
  const Totals first = totals(*mesh, u);
  long refined = 0, coarsened = 0;
  int deepest = 0;
  double worst = 0;
  for (int round = 0; round < 8; ++round) {
    run_steps(*mesh, u, 3);
    RegridResult r = regrid(*mesh, random_local_flags(*mesh, 100 + round), {RegridPack{&u, ProlongationSlope::limited}});
    mesh = std::move(r.mesh);
    refined += r.refined;
    coarsened += r.coarsened;
    ASSERT_EQ(unbalanced_pairs(mesh->tree()), 0) << "round " << round;
    for (int g = 0; g < mesh->tree().size(); ++g) deepest = std::max(deepest, mesh->tree().leaf(g).level);
    const Totals now = totals(*mesh, u);
    for (int v = 0; v < cons::count; ++v)
      if (v != cons::momentum(2)) worst = std::max(worst, std::fabs(now.value[v] - first.value[v]) / first.magnitude[v]);
    // Round-off of sums over ~1e4 cells of O(1) values, through prolongation (3 terms per
    // value) and restriction (a mean of 4): ~1e-15 of the sum of magnitudes per round.
    for (int v = 0; v < cons::count; ++v)
      if (v != cons::momentum(2)) EXPECT_NEAR(now.value[v], first.value[v], 1e-13 * first.magnitude[v]) << "variable " << v << " round " << round;
  }
  if (world_rank() == 0)
    std::printf("8 regrids: %ld leaves refined, %ld coarsened, deepest level %d, %d patches at the end; largest drift "
                "%.2e of the sum of magnitudes\n",
                refined, coarsened, deepest, mesh->tree().size(), worst);
  // The test must have crossed every path: refinement, coarsening, and the deepest level.
  EXPECT_GT(refined, 0);
  EXPECT_GT(coarsened, 0);
  EXPECT_EQ(deepest, 2);
}

TEST(Regrid, RankCountDoesNotChangeTheResultAcrossRegrids) {
  std::unique_ptr<Mesh> split = root_mesh(world_rank(), world_size()), whole = root_mesh(0, 1);
  Pack5 a = gas_pack(*split), b = gas_pack(*whole);
  set_gas_state(*split, a);
  set_gas_state(*whole, b);
  for (int round = 0; round < 5; ++round) {
    run_steps(*split, a, 2);
    run_steps(*whole, b, 2);
    RegridResult ra = regrid(*split, random_local_flags(*split, 7 + round), {RegridPack{&a, ProlongationSlope::limited}});
    RegridResult rb = regrid(*whole, random_local_flags(*whole, 7 + round), {RegridPack{&b, ProlongationSlope::limited}});
    split = std::move(ra.mesh);
    whole = std::move(rb.mesh);
  }
  ASSERT_EQ(split->tree().size(), whole->tree().size());
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  const PatchShape& s = split->shape();
  long differ = 0;
  for (int lp = 0; lp < split->num_local(); ++lp) {
    const int gid = split->local_gids()[lp];
    for (int v = 0; v < cons::count; ++v)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i)
          if (ha(lp, v, 0, j, i) != hb(gid, v, 0, j, i)) ++differ;
  }
  EXPECT_EQ(sum_over_ranks(double(differ)), 0) << "cells that differ from the one-rank run";
}

TEST(Regrid, RefiningEverythingAndCoarseningBackIsTheIdentity) {
  std::unique_ptr<Mesh> mesh = root_mesh(world_rank(), world_size());
  Pack5 u = gas_pack(*mesh);
  set_gas_state(*mesh, u);
  auto before = Kokkos::create_mirror(Kokkos::HostSpace(), u);
  Kokkos::deep_copy(before, u);
  // The refined mesh's rank boundaries in the middle of families (at 4k + 2), so that on
  // several ranks coarsening them back first moves patches to bring each family onto one rank.
  std::vector<int> mid_family(world_size() + 1, 64);
  mid_family[0] = 0;
  for (int r = 1; r < world_size(); ++r) mid_family[r] = (r * 64 / world_size()) / 4 * 4 + 2;
  RegridResult up =
      regrid(*mesh, std::vector<int>(mesh->num_local(), 1), {RegridPack{&u, ProlongationSlope::limited}}, mid_family);
  EXPECT_EQ(up.refined, 4 * 16);
  RegridResult down = regrid(*up.mesh, std::vector<int>(up.mesh->num_local(), -1), {RegridPack{&u, ProlongationSlope::limited}});
  EXPECT_EQ(down.coarsened, 16);
  ASSERT_EQ(down.mesh->num_local(), int(before.extent(0)));
  auto after = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  const PatchShape& s = down.mesh->shape();
  double worst = 0;
  for (int lp = 0; lp < down.mesh->num_local(); ++lp)
    for (int v = 0; v < cons::count; ++v)
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i)
          worst = std::max(worst, std::fabs(after(lp, v, 0, j, i) - before(lp, v, 0, j, i)));
  // Values of order 1 to 10: the mean of four prolonged children differs from the parent by a
  // few ulps.
  EXPECT_LT(worst, 1e-14 * 10);
}

TEST(Regrid, ALinearFieldStaysLinearWhenAPatchAndItsCoarserNeighbourRefineTogether) {
  // rho = 1 + x (periodic in y, so only the x seam breaks the line; every patch checked lies in
  // 1/4 <= x <= 3/4, three root patches from it). First root (1,1) refines; then its child
  // (3,2) on level 1 and its coarser face neighbour, root (2,1), refine in the same regrid, so
  // that child's parent ghosts at x = 1/2 are prolonged from root (2,1)'s old cells, and 2:1
  // balance refines roots (1,0) and (2,0) as well. Limited-linear prolongation reproduces a
  // linear field (minmod of equal slopes is that slope) and restriction of it is linear, so
  // every cell of the final mesh there is 1 + x_centre to round-off: 1e-14 on values of 1 to 2.
  // A child prolonged from ghosts that were not filled, or filled from the wrong cells, leaves
  // the line by a fraction of its parent's step h = 1/32.
  std::unique_ptr<Mesh> mesh = root_mesh(world_rank(), world_size());
  Pack5 u = gas_on_a_density_line(*mesh);
  auto flags_for = [](const Mesh& m, const std::vector<std::array<int, 3>>& level_x_y) {
    std::vector<int> flags(m.num_local(), 0);
    for (int lp = 0; lp < m.num_local(); ++lp) {
      const LogicalLocation& loc = m.tree().leaf(m.local_gids()[lp]);
      for (const auto& l : level_x_y)
        if (loc.level == l[0] && loc.lx[0] == l[1] && loc.lx[1] == l[2]) flags[lp] = 1;
    }
    return flags;
  };
  RegridResult first = regrid(*mesh, flags_for(*mesh, {{0, 1, 1}}), {RegridPack{&u, ProlongationSlope::limited}});
  ASSERT_EQ(first.refined, 4);
  RegridResult second =
      regrid(*first.mesh, flags_for(*first.mesh, {{1, 3, 2}, {0, 2, 1}}), {RegridPack{&u, ProlongationSlope::limited}});
  // (3,2) and root (2,1) as asked, roots (1,0) and (2,0) for balance: 16 new leaves.
  EXPECT_EQ(second.refined, 16);
  EXPECT_EQ(unbalanced_pairs(second.mesh->tree()), 0);
  const Mesh& m = *second.mesh;
  const PatchShape& s = m.shape();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  double worst = 0;
  long checked = 0, on_level_2 = 0;
  for (int lp = 0; lp < m.num_local(); ++lp) {
    const PatchGeometry& g = m.geometry(lp);
    if (g.centre(0, 0) < 0.25 || g.centre(0, s.n[0] - 1) > 0.75) continue;
    on_level_2 += m.tree().leaf(m.local_gids()[lp]).level == 2;
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) {
        worst = std::max(worst, std::fabs(h(lp, cons::density, 0, j, i) - (1.0 + g.centre(0, i - s.ng[0]))));
        ++checked;
      }
  }
  EXPECT_LT(max_over_ranks(worst), 1e-14);
  EXPECT_EQ(sum_over_ranks(double(on_level_2)), 4.0) << "the children of (3,2) are among the checked patches";
  EXPECT_GT(sum_over_ranks(double(checked)), 0.0);
}

TEST(Regrid, RefinedChildrenOfAReactingStateKeepTheirMassFractionsSummingToOne) {
  // A state with 4 species (VarLayout::species0 = 5) whose mass fractions sum to 1 in every
  // cell, random otherwise; every patch refined. With its layout passed (as the runs do), each
  // child's rho Y_i sum to its rho within 1e-14 relative (a few operations on values of order
  // 1: coarse_fine_ops.hpp ties their limiter factors). Without the species in the layout, the
  // same state's children break the sum by more than 1e-4: the tie, not the data, keeps it.
  const VarLayout layout = make_layout(2, 0, true);
  ASSERT_EQ(layout.species0, 5);
  auto worst_after_refining = [&](const VarLayout& given) {
    auto mesh = std::make_unique<Mesh>(unit_box(2, 4, 8), periodic_everywhere(), world_rank(), world_size(), layout,
                                       ReplicatedForest(2, {4, 4, 1}, {true, true, true}, 2));
    const PatchShape& s = mesh->shape();
    Pack5 u("reacting", mesh->num_local(), layout.nvar, s.total(2), s.total(1), s.total(0));
    set_random_reacting_state(*mesh, u, layout, 1000);
    RegridResult up = regrid(*mesh, std::vector<int>(mesh->num_local(), 1),
                             {RegridPack{&u, ProlongationSlope::limited, rule_of_layout(*mesh, given)}});
    EXPECT_EQ(up.refined, 4 * 16);
    auto fine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    const PatchShape& f = up.mesh->shape();
    double worst = 0;
    for (int lp = 0; lp < up.mesh->num_local(); ++lp)
      for (int j = f.begin(1); j < f.end(1); ++j)
        for (int i = f.begin(0); i < f.end(0); ++i) worst = std::max(worst, fraction_sum_error(fine, layout, lp, 0, j, i));
    return max_over_ranks(worst);
  };
  VarLayout untied = layout;
  untied.species0 = -1;
  EXPECT_LT(worst_after_refining(layout), 1e-14);
  EXPECT_GT(worst_after_refining(untied), 1e-4);
}

TEST(Regrid, ChildrenBesideAReflectingWallSeeTheWallFlipTheirMaterialsShear) {
  // A solid (one stress branch: 9 variables) on a mesh whose halo layout is a wider material's
  // (two branches: 13), as in a multi-material run, with a reflecting wall at x = 0. Its shear
  // stress rho S_xy = b x is odd about the wall, so with the wall's flip the ghost cells
  // continue the line, and the children of the wall cells (central slopes, not limited on a
  // monotone line) are exactly b x_child, within 1e-14 of b. Without RegridPack::ghosts the
  // fill falls back to a layout of the pack's size with no stress branches (the mesh's has
  // 13 variables, the pack 9), so the ghost mirrors S_xy unflipped, the wall cell is a local minimum and its children flat:
  // off by b h / 4 at the wall.
  const VarLayout solid = make_layout(2, 1, false), wider = make_layout(2, 2, false);
  const int shear = solid.stress(0, 3);
  const double b = 3.0;
  BoundaryConditions bc = periodic_everywhere();
  bc.kind[0] = bc.kind[1] = BoundaryKind::reflecting;
  auto worst_at_the_wall = [&](bool own, Pack5& u, std::unique_ptr<Mesh>& mesh) {
    RegridPack p{&u, ProlongationSlope::limited};
    if (own) p.ghosts = rule_of_layout(*mesh, solid);
    RegridResult up = regrid(*mesh, std::vector<int>(mesh->num_local(), 1), {p});
    auto fine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    double worst = 0;
    for_cells_beside_low_x(*up.mesh, [&](int lp, int j, int i, double x) {
      worst = std::max(worst, std::fabs(fine(lp, shear, 0, j, i) - b * x) / b);
    });
    return max_over_ranks(worst);
  };
  double worst[2];
  for (int own = 0; own < 2; ++own) {
    auto mesh = std::make_unique<Mesh>(unit_box(2, 4, 8), bc, world_rank(), world_size(), wider,
                                       ReplicatedForest(2, {4, 4, 1}, {false, true, true}, 2));
    const PatchShape& s = mesh->shape();
    Pack5 u("solid", mesh->num_local(), solid.nvar, s.total(2), s.total(1), s.total(0));
    auto h = Kokkos::create_mirror_view(u);
    for (int lp = 0; lp < mesh->num_local(); ++lp) {
      const PatchGeometry& g = mesh->geometry(lp);
      for (int j = s.begin(1); j < s.end(1); ++j)
        for (int i = s.begin(0); i < s.end(0); ++i) {
          const double x = g.centre(0, i - s.ng[0]);
          h(lp, cons::density, 0, j, i) = 1.0;
          h(lp, cons::energy, 0, j, i) = 2.0;
          h(lp, shear, 0, j, i) = b * x;
        }
    }
    Kokkos::deep_copy(u, h);
    worst[own] = worst_at_the_wall(own, u, mesh);
  }
  const double h_fine = 1.0 / 64;
  EXPECT_LT(worst[1], 1e-14);
  EXPECT_GT(worst[0], 0.2 * h_fine) << "without the pack's layout the wall cell's children should be flat";
}

TEST(Regrid, ChildrenBesideAPistonSeeTheirMaterialsOwnInflowState) {
  // Several materials: only the piston's material takes the mesh's Rankine-Hugoniot inflow
  // state, the others zero gradient (HydroSolver::set_piston_inflow). The regrid must fill
  // each pack's parents with its own. A gas with rho = 1 + x and a piston at x = 0 whose
  // mesh inflow density continues that line into the first ghost layer (1 - h/2):
  // - with the mesh's inflow, the children of the wall cells lie on the line (central slopes
  //   on a monotone line are not limited): within 1e-14;
  // - with a rule of zero gradient, the wall cell is the least of its stencil, so the
  //   limiter makes its children flat: each equals its parent within 1e-14, h/4 off the line.
  const double h = 1.0 / 32;
  BoundaryConditions bc = periodic_everywhere();
  bc.kind[0] = bc.kind[1] = BoundaryKind::piston;
  bc.hugoniot_inflow = true;
  bc.inflow_density[0] = 1.0 - 0.5 * h;
  bc.inflow_energy[0] = 2.0;
  auto children_at_the_piston = [&](bool zero_gradient_rule, double* off_line, double* off_parent) {
    auto mesh = mesh_walled_in_x(bc);
    Pack5 u = gas_on_a_density_line(*mesh);
    MaterialGhostFill rule = rule_of_layout(*mesh, VarLayout());
    if (zero_gradient_rule) {
      rule.side_inflow = RealView1("zero_gradient_inflow", 12);  // density 0 on every side
    }
    RegridResult up = regrid(*mesh, std::vector<int>(mesh->num_local(), 1), {RegridPack{&u, ProlongationSlope::limited, rule}});
    auto fine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    double line = 0, parent = 0;
    for_cells_beside_low_x(*up.mesh, [&](int lp, int j, int i, double x) {
      line = std::max(line, std::fabs(fine(lp, cons::density, 0, j, i) - (1.0 + x)));
      parent = std::max(parent, std::fabs(fine(lp, cons::density, 0, j, i) - (1.0 + 0.5 * h)));
    });
    *off_line = max_over_ranks(line);
    *off_parent = max_over_ranks(parent);
  };
  double line, parent;
  children_at_the_piston(false, &line, &parent);
  EXPECT_LT(line, 1e-14) << "the mesh's inflow continues the line";
  EXPECT_GT(parent, 0.2 * h);
  children_at_the_piston(true, &line, &parent);
  EXPECT_LT(parent, 1e-14) << "zero gradient: the wall cell is its stencil's least, its children flat";
  EXPECT_GT(line, 0.2 * h);
}

TEST(Regrid, ChildrenBesideAFreeSurfaceSeeItsReleasedGhosts) {
  // A gas with rho = 1 + x, at rest with rho E = 2, and free surfaces at x = 0 and x = 1. The
  // solver's ghost fill copies the wall cell and then releases the copy to zero traction
  // (ghost/free_surface.hpp): for a gas rho - p / c^2 = rho (1 - 1 / gamma) is below rho / 2,
  // so the ghost holds rho_w / 2 (FreeSurface.StrongReleaseIsBoundedAtHalfTheDensity). The
  // regrid must prolong the wall cell (rho_w = 1 + h/2) from that ghost:
  // - released: the central slope (rho_w + h - rho_w / 2) / 2 per cell would put the outer
  //   child above its face neighbour 1 + 3h/2, so the Barth-Jespersen bound scales both
  //   departures to exactly h: the children are rho_w - h and rho_w + h (within 1e-14);
  // - not released (the copy is zero gradient): the wall cell is its stencil's least, so its
  //   children are flat, each equal to rho_w.
  const double h = 1.0 / 32, rho_w = 1.0 + 0.5 * h;
  BoundaryConditions bc = periodic_everywhere();
  bc.kind[0] = bc.kind[1] = BoundaryKind::free_surface;
  auto worst_off = [&](bool released, double* off_released, double* off_parent) {
    auto mesh = mesh_walled_in_x(bc);
    Pack5 u = gas_on_a_density_line(*mesh);
    MaterialGhostFill rule = rule_of_layout(*mesh, VarLayout());
    EXPECT_TRUE(rule.free_surfaces) << "the rule of a mesh with free-surface sides releases them";
    rule.free_surfaces = released;
    RegridResult up = regrid(*mesh, std::vector<int>(mesh->num_local(), 1), {RegridPack{&u, ProlongationSlope::limited, rule}});
    auto fine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
    double off_r = 0, off_p = 0;
    for_cells_beside_low_x(*up.mesh, [&](int lp, int j, int i, double x) {  // the wall cell's two children
      const double child = fine(lp, cons::density, 0, j, i);
      off_r = std::max(off_r, std::fabs(child - (x < 0.5 * h ? rho_w - h : rho_w + h)));
      off_p = std::max(off_p, std::fabs(child - rho_w));
    });
    *off_released = max_over_ranks(off_r);
    *off_parent = max_over_ranks(off_p);
  };
  double off_released, off_parent;
  worst_off(true, &off_released, &off_parent);
  EXPECT_LT(off_released, 1e-14) << "the released ghost steepens the wall cell's slope to the bound";
  EXPECT_GT(off_parent, 0.9 * h);
  worst_off(false, &off_released, &off_parent);
  EXPECT_LT(off_parent, 1e-14) << "unreleased: the copied ghost leaves the wall cell's children flat";
  EXPECT_GT(off_released, 0.9 * h);
}

TEST(Regrid, BitFlagsAreCopiedToChildrenAndOredIntoParents) {
  // The ghost-fluid bond state: a bit per material pair, stored as reals. Refining copies a
  // cell's bits to its children; coarsening ORs them (a mean would give fractions).
  std::unique_ptr<Mesh> mesh = root_mesh(world_rank(), world_size());
  const PatchShape& s = mesh->shape();
  Pack5 bits("bond_state", mesh->num_local(), 1, s.total(2), s.total(1), s.total(0));
  // Every root cell (i, j) of patch gid holds (i + j + gid) % 8: three pairs' bits in all patterns.
  auto h = Kokkos::create_mirror_view(bits);
  for (int lp = 0; lp < mesh->num_local(); ++lp)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i) h(lp, 0, 0, j, i) = Real((i + j + mesh->local_gids()[lp]) % 8);
  Kokkos::deep_copy(bits, h);
  RegridResult up = regrid(*mesh, std::vector<int>(mesh->num_local(), 1), {RegridPack{&bits, ProlongationSlope::bit_flags}});
  auto fine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bits);
  long wrong = 0;
  for (int lp = 0; lp < up.mesh->num_local(); ++lp) {
    const LogicalLocation& loc = up.mesh->tree().leaf(up.mesh->local_gids()[lp]);
    const int parent_gid = int(mesh->tree().find([&] {
      LogicalLocation p;
      p.level = 0;
      p.lx = {loc.lx[0] / 2, loc.lx[1] / 2, 0};
      return p;
    }()));
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        // The parent cell's interior indices (the patch is n cells wide, ghosts offset ng).
        const int pi = int((loc.lx[0] * s.n[0] + i) / 2 - (loc.lx[0] / 2) * s.n[0]) + s.ng[0];
        const int pj = int((loc.lx[1] * s.n[1] + j) / 2 - (loc.lx[1] / 2) * s.n[1]) + s.ng[1];
        wrong += fine(lp, 0, 0, j + s.ng[1], i + s.ng[0]) != Real((pi + pj + parent_gid) % 8);
      }
  }
  EXPECT_EQ(wrong, 0);
  // Coarsen back after clearing every bit but one child's in each family of cells: the
  // parent holds that child's bits (OR of 0s and them), and 0 where every child is 0.
  for (int lp = 0; lp < up.mesh->num_local(); ++lp)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i)
        if ((i - s.ng[0]) % 2 != 1 || (j - s.ng[1]) % 2 != 0) fine(lp, 0, 0, j, i) = 0;
  Kokkos::deep_copy(bits, fine);
  RegridResult down = regrid(*up.mesh, std::vector<int>(up.mesh->num_local(), -1), {RegridPack{&bits, ProlongationSlope::bit_flags}});
  auto back = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bits);
  wrong = 0;
  for (int lp = 0; lp < down.mesh->num_local(); ++lp)
    for (int j = s.begin(1); j < s.end(1); ++j)
      for (int i = s.begin(0); i < s.end(0); ++i)
        wrong += back(lp, 0, 0, j, i) != Real((i + j + down.mesh->local_gids()[lp]) % 8);
  EXPECT_EQ(wrong, 0);
}
