// The end-of-step interface kernels on hand-made levelsets, against values worked out here:
// non-penetration (levelset/non_penetration), contact closure (gfm/contact_closure) and the
// transport of the bond state (gfm/interface_state_transport). One 32 x 32 patch of unit
// cells with 6 ghost layers; every levelset is written analytically on every cell, ghosts
// included, so no halo exchange is involved.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "gfm/contact_closure.hpp"
#include "gfm/interface_state_transport.hpp"
#include "levelset/non_penetration.hpp"
#include "mesh/mesh.hpp"
#include "material_fixtures.hpp"

using namespace pbxshock;

namespace {
constexpr int n = 32, ng = 6;

struct Patch {
  Mesh mesh;
  Patch() : mesh(spec(), BoundaryConditions(), 0, 1) {}
  static MeshSpec spec() {
    MeshSpec s;
    s.cells = {n, n, 1};
    s.patch_cells = {n, n, 1};
    s.hi = {double(n), double(n), 1};
    s.ghost_layers = ng;
    return s;
  }
  const PatchShape& shape() const { return mesh.shape(); }
  Pack5 pack(int components) const {
    const auto& s = shape();
    return Pack5("test_pack", 1, components, 1, s.total(1), s.total(0));
  }
  // f(component, x, y) at every cell centre, ghosts included (x, y in cells from the corner).
  void fill(const Pack5& p, const std::function<double(int, double, double)>& f) const {
    auto h = Kokkos::create_mirror(p);
    for (int c = 0; c < int(p.extent(1)); ++c)
      for (int j = 0; j < shape().total(1); ++j)
        for (int i = 0; i < shape().total(0); ++i) h(0, c, 0, j, i) = f(c, i - ng + 0.5, j - ng + 0.5);
    Kokkos::deep_copy(p, h);
  }
};

InterfaceLaws laws_with(bool bonded, const Pack5& state, double contact_gap) {
  InterfaceLaws l;
  for (int pair = 0; pair < max_material_pairs; ++pair) {
    l.bonded[pair] = bonded;
    l.cohesive_strength[pair] = 0;
  }
  l.contact_gap = contact_gap;
  l.state = state;
  return l;
}

auto host(const Pack5& p) {
  auto h = Kokkos::create_mirror(p);
  Kokkos::deep_copy(h, p);
  return h;
}
}  // namespace

// Three levelsets at one cell each way: where two are positive the larger wins and the other
// becomes minus the winner (0.3, 0.5, -0.2 -> -0.5, 0.5, -0.2); where all three are (0.4, 0.1,
// 0.2) both losers become -0.4; a gap (all negative) is left exactly as it was.
TEST(InterfaceKernels, NonPenetrationClipsOverlapsAndLeavesGaps) {
  const Patch patch;
  const Pack5 phi = patch.pack(3);
  const double overlap2[3] = {0.3, 0.5, -0.2}, overlap3[3] = {0.4, 0.1, 0.2}, gap[3] = {-0.1, -0.3, -2};
  patch.fill(phi, [&](int c, double x, double) { return x < 10 ? overlap2[c] : (x < 20 ? overlap3[c] : gap[c]); });
  clip_overlapping_levelsets(patch.shape(), phi);
  const auto h = host(phi);
  const int j = ng + 5;
  const double want2[3] = {-0.5, 0.5, -0.2}, want3[3] = {0.4, -0.4, -0.4};
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(h(0, c, 0, j, ng + 5), want2[c]) << c;
    EXPECT_EQ(h(0, c, 0, j, ng + 15), want3[c]) << c;
    EXPECT_EQ(h(0, c, 0, j, ng + 25), gap[c]) << c;
  }
}

namespace {
// Two ideal-gas packs (rho 1, pressure p) moving along x at u_a and u_b; material a fills x < 16 - g/2,
// b fills x > 16 + g/2 (exact distances).
struct GapCase {
  Patch patch;
  MaterialModel gas;
  Pack5 phi, before, state, ua, ub;
  GhostFluidMaterials mats;
  GapCase(double g, double u_a, double u_b, double p = 1) {
    gas.eos.kind = EosKind::ideal_gas;
    gas.eos.gamma = 1.4;
    gas.vars = make_layout(2, 0, false);
    phi = patch.pack(2);
    before = patch.pack(2);
    state = patch.pack(1);
    ua = patch.pack(gas.vars.nvar);
    ub = patch.pack(gas.vars.nvar);
    patch.fill(phi, [&](int c, double x, double) { return c == 0 ? 16 - 0.5 * g - x : x - 16 - 0.5 * g; });
    Kokkos::deep_copy(before, phi);
    const double e = p / 0.4;
    auto state_of = [&](double u) {
      return [=](int v, double, double) {
        return v == cons::density ? 1.0 : v == cons::mom_x ? u : v == cons::energy ? e + 0.5 * u * u : 0.0;
      };
    };
    patch.fill(ua, state_of(u_a));
    patch.fill(ub, state_of(u_b));
    mats.count = 2;
    mats.model[0] = mats.model[1] = flux_model(gas);
    mats.u[0] = ua;
    mats.u[1] = ub;
  }
  void close(bool bonded) {
    close_contact_gaps(patch.shape(), patch.mesh.dx(), mats, laws_with(bonded, state, 0.5), 5.5, before, phi);
  }
};
}  // namespace

// A gap of 0.3 cells (within the contact gap of 0.5): a bonded pair, or an unbonded one whose
// surfaces approach, is closed onto the mid-surface x = 16 (phi_a = 16 - x = -phi_b, to
// round-off); an unbonded pair pulling apart keeps its gap; a gap of 0.8 cells is void and
// stays, bonded or not. The law's test is the acoustic contact of the two cells: with
// Z = rho c = sqrt(1.4 p), p = 0.01 and u_b - u_a = 1 it is (2 Z (-p) + Z^2) / (2 Z) = +0.049,
// a tension (parting); at p = 1 the same velocities give -0.41, a gas that presses on.
TEST(InterfaceKernels, ContactClosureClosesOnlyTouchingGapsThatShouldClose) {
  auto at = [](const Pack5& phi, int c, int i) { return host(phi)(0, c, 0, ng + 8, ng + i); };
  for (int i : {13, 15, 16, 18}) {
    GapCase bonded(0.3, 1, 2);  // bonded: closed even though b runs away
    bonded.close(true);
    EXPECT_NEAR(at(bonded.phi, 0, i), 16 - (i + 0.5), 1e-12) << i;
    EXPECT_NEAR(at(bonded.phi, 1, i), (i + 0.5) - 16, 1e-12) << i;
    GapCase approaching(0.3, 2, 1);
    approaching.close(false);
    EXPECT_NEAR(at(approaching.phi, 0, i) + at(approaching.phi, 1, i), 0, 1e-12) << i;
    GapCase parting(0.3, 1, 2, 0.01), pressing(0.3, 1, 2, 1);
    parting.close(false);
    pressing.close(false);
    EXPECT_NEAR(at(pressing.phi, 0, i) + at(pressing.phi, 1, i), 0, 1e-12) << i;
    EXPECT_EQ(at(parting.phi, 0, i), 16 - 0.15 - (i + 0.5)) << i;
    GapCase wide(0.8, 2, 1);
    wide.close(true);
    EXPECT_EQ(at(wide.phi, 1, i), (i + 0.5) - 16 - 0.5 * 0.8) << i;
  }
}

namespace {
// A bonded interface along the line through (16, y0) at angle `tilt` from the x axis, material a
// below it; cells within 1.5 cells of it (where the extension decides) whose tangential
// coordinate lies in [-4, 4) start debonded. The interface then moves by 0.4 cells along its normal per step, 10 steps, and the
// state is carried after each. Returns how many cells within half a cell of the final surface
// are debonded, and whether any of them lies outside the stretch [-4, 4) (a creep along it).
struct CarryResult {
  int on_surface = 0, outside_stretch = 0, stretch_cells = 0;
};
CarryResult carry_along(double tilt, int steps) {
  const Patch patch;
  const Pack5 phi = patch.pack(2), state = patch.pack(1), before = patch.pack(1);
  const double nx = -std::sin(tilt), ny = std::cos(tilt), y0 = 10, reach = 5.5;
  auto signed_height = [&](double x, double y, double offset) { return (x - 16) * nx + (y - y0) * ny - offset; };
  auto tangential = [&](double x, double y) { return (x - 16) * ny - (y - y0) * nx; };
  patch.fill(state, [&](int, double x, double y) {
    return std::fabs(signed_height(x, y, 0)) <= 1.5 && tangential(x, y) >= -4 && tangential(x, y) < 4 ? 1.0 : 0.0;
  });
  const InterfaceLaws laws = laws_with(true, state, 0.5);
  double offset = 0;
  for (int step = 0; step < steps; ++step) {
    offset += 0.4;
    patch.fill(phi, [&](int c, double x, double y) {
      const double h = signed_height(x, y, offset);
      return c == 0 ? -h : h;
    });
    Kokkos::deep_copy(before, state);
    carry_interface_state(patch.shape(), patch.mesh.dx(), phi, 2, laws, reach, before);
  }
  CarryResult r;
  const auto s = host(state);
  for (int j = ng; j < ng + n; ++j)
    for (int i = ng; i < ng + n; ++i) {
      const double x = i - ng + 0.5, y = j - ng + 0.5;
      if (std::fabs(signed_height(x, y, offset)) > 0.5) continue;
      const double t = tangential(x, y);
      const bool inside = t >= -4 && t < 4;
      r.stretch_cells += inside;
      if (s(0, 0, 0, j, i) == 1) {
        ++r.on_surface;
        r.outside_stretch += !inside;
      }
    }
  return r;
}
}  // namespace

// After 4 and after 10 cells of normal motion the debonded stretch (8 cells long) is still where
// it was along the surface: every cell within half a cell of the final surface whose tangential
// coordinate lies in it is debonded, for a surface along the grid and one tilted by 30 degrees
// (closest points then fall between cells). Outside the stretch: none along the grid. At the
// tilt the stretch grows at its ends (measured: 1 cell after 4 cells of motion, 4 after 10,
// with the multilinear sample; 4 after 4 with a nearest-cell sample): a known limit, asserted
// here so that it cannot get worse unnoticed (at most 1 cell per 2.5 cells of motion), not a
// bound we claim is right. See interface_state_transport.hpp.
TEST(InterfaceKernels, BondStateMovesWithTheInterfaceAndCreepsOnlyAtTiltedEnds) {
  for (double degrees : {0.0, 30.0})
    for (int steps : {10, 25}) {
      const CarryResult r = carry_along(degrees * M_PI / 180, steps);
      std::printf("tilt %.0f deg, %d steps: %d debonded cells on the final surface, %d in the stretch, %d outside it\n",
                  degrees, steps, r.on_surface, r.stretch_cells, r.outside_stretch);
      EXPECT_GT(r.stretch_cells, 5);
      EXPECT_EQ(r.on_surface - r.outside_stretch, r.stretch_cells) << degrees << " " << steps;
      EXPECT_LE(r.outside_stretch, degrees == 0 ? 0 : 0.4 * steps * 0.4) << degrees << " " << steps;
    }
}
