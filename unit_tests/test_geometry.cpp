// Shapes and their exact signed distances (src/geometry, kernels/levelset): distances to
// segments and arcs by hand; circle and rectangle against their closed forms; the notched
// crystal of SPEC §6 case 1 against its boundary written out by hand, corners included (where
// a min/max combination of signed distances is wrong); a rounded notch by hand; a union of
// circles against a densely sampled boundary; the device fill against the host; bad shapes.
#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "geometry/composite_boundary.hpp"
#include "geometry/device_shape.hpp"
#include "geometry/geometry_parameters.hpp"
#include "input/validate.hpp"

using namespace pbxshock;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double um = 1e-6;

// An independent distance to segment ab (by projection, written here again on purpose).
double reference_segment_distance(double x, double y, double ax, double ay, double bx, double by) {
  const double ex = bx - ax, ey = by - ay;
  const double t = std::max(0.0, std::min(1.0, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)));
  return std::hypot(x - ax - t * ex, y - ay - t * ey);
}

Teuchos::ParameterList shape(const std::string& type) {
  Teuchos::ParameterList s;
  s.set("type", type);
  return s;
}

ShapeSet geometry_of(const Teuchos::ParameterList& user) {
  return read_geometry(validate_and_default(user, geometry_parameters(), "Geometry"));
}

// SPEC §6 case 1: crystal below y = 80 um, less a 90-degree notch opening upward from (100, 50).
Teuchos::ParameterList notched_crystal(double rounding = 0) {
  Teuchos::ParameterList g("Geometry");
  auto lower = shape("half_plane");
  lower.set("y", 80 * um);
  g.set("lower", lower);
  auto notch = shape("v_notch");
  notch.set("x", 100 * um);
  notch.set("y", 50 * um);
  notch.set("opening_angle", 90.0);
  notch.set("rounding_radius", rounding);
  g.set("notch", notch);
  auto crystal = shape("difference");
  crystal.set("of", std::string("lower, notch"));
  g.set("crystal", crystal);
  return g;
}
const double domain_lo[2] = {0, 0}, domain_hi[2] = {200 * um, 120 * um};
}  // namespace

TEST(Geometry, PieceDistancesByHand) {
  BoundaryPiece s;
  s.a[0] = 0; s.a[1] = 0; s.b[0] = 2; s.b[1] = 0;
  EXPECT_DOUBLE_EQ(piece_distance(s, 1, 1), 1.0);
  EXPECT_DOUBLE_EQ(piece_distance(s, 3, 4), std::sqrt(17.0));
  EXPECT_DOUBLE_EQ(piece_distance(s, -1, 0), 1.0);
  // A quarter arc of the unit circle from (1, 0) to (0, 1).
  BoundaryPiece a;
  a.kind = PieceKind::arc;
  a.a[0] = 1; a.a[1] = 0; a.b[0] = 0; a.b[1] = 1; a.r = 1; a.sweep = pi / 2;
  EXPECT_DOUBLE_EQ(piece_distance(a, 2, 0), 1.0);
  EXPECT_DOUBLE_EQ(piece_distance(a, 0, 0), 1.0);
  EXPECT_DOUBLE_EQ(piece_distance(a, 0.5, 0.5), 1 - std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(piece_distance(a, -1, -1), std::sqrt(5.0));  // beyond the ends: the nearer end
  // Three quarters, from (0, 1) round through (-1, 0) and (0, -1) to (1, 0).
  a.a[0] = 0; a.a[1] = 1; a.b[0] = 1; a.b[1] = 0; a.sweep = 1.5 * pi;
  EXPECT_DOUBLE_EQ(piece_distance(a, -3, 0), 2.0);
  EXPECT_DOUBLE_EQ(piece_distance(a, 2, 2), std::hypot(2.0, 1.0));  // the gap: the ends
}

TEST(Geometry, CircleAndRectangleMatchTheirClosedForms) {
  Teuchos::ParameterList g("Geometry");
  auto disk = shape("circle");
  disk.set("x", 0.3);
  disk.set("y", -0.2);
  disk.set("radius", 0.7);
  g.set("disk", disk);
  auto box = shape("rectangle");
  box.set("x_low", -0.5);
  box.set("y_low", -0.25);
  box.set("x_high", 1.5);
  box.set("y_high", 0.75);
  g.set("box", box);
  const ShapeSet set = geometry_of(g);
  const double lo[2] = {-2, -2}, hi[2] = {2, 2};
  const ShapeLevelset circle = shape_levelset(set, "disk", lo, hi), rect = shape_levelset(set, "box", lo, hi);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    const double x = u(rng), y = u(rng);
    worst = std::max(worst, std::fabs(circle.signed_distance(x, y) - (0.7 - std::hypot(x - 0.3, y + 0.2))));
    // The box's closed form: q = |p - centre| - half sizes.
    const double qx = std::fabs(x - 0.5) - 1.0, qy = std::fabs(y - 0.25) - 0.5;
    const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)), inside = std::min(std::max(qx, qy), 0.0);
    worst = std::max(worst, std::fabs(rect.signed_distance(x, y) + outside + inside));
  }
  EXPECT_LT(worst, 1e-14);  // round-off of distances of order 1
}

TEST(Geometry, NotchedCrystalIsExactAtItsCorners) {
  const ShapeSet set = geometry_of(notched_crystal());
  const ShapeLevelset crystal = shape_levelset(set, "crystal", domain_lo, domain_hi);
  // The boundary by hand: the surface y = 80 left of x = 70 and right of x = 130, and the
  // notch's edges from (70, 80) down to the apex (100, 50) and up to (130, 80).
  auto reference = [](double x, double y) {
    double d = reference_segment_distance(x, y, -300 * um, 80 * um, 70 * um, 80 * um);
    d = std::min(d, reference_segment_distance(x, y, 70 * um, 80 * um, 100 * um, 50 * um));
    d = std::min(d, reference_segment_distance(x, y, 100 * um, 50 * um, 130 * um, 80 * um));
    d = std::min(d, reference_segment_distance(x, y, 130 * um, 80 * um, 500 * um, 80 * um));
    const bool in_notch = std::fabs(x - 100 * um) < y - 50 * um;
    return (y <= 80 * um && !in_notch) ? d : -d;
  };
  double worst = 0;
  for (int j = 0; j < 240; ++j)
    for (int i = 0; i < 400; ++i) {
      const double x = (i + 0.5) * 0.5 * um, y = (j + 0.5) * 0.5 * um;
      worst = std::max(worst, std::fabs(crystal.signed_distance(x, y) - reference(x, y)));
    }
  EXPECT_LT(worst, 1e-18);  // round-off of distances of order 1e-4 m
  // In the binder beside the corner at (70, 80), the nearest crystal surface is the notch's
  // edge, 6 / sqrt(2) um away; the surface line y = 80 above the notch is 1 um away but is
  // no longer the crystal's (a min/max combination of the two shapes' distances gives -1 um).
  EXPECT_NEAR(crystal.signed_distance(75 * um, 81 * um), -6 / std::sqrt(2.0) * um, 1e-18);
  EXPECT_NEAR(crystal.signed_distance(100 * um, 40 * um), 10 * um, 1e-18);  // below the apex
}

TEST(Geometry, RoundedNotchByHand) {
  // Rounding radius 9 um at a 90-degree apex: the arc's centre lies 9 / sin 45 = 12.728 um
  // above the apex, and the rounded notch is the set within 9 um of the wedge from there.
  const ShapeSet set = geometry_of(notched_crystal(9 * um));
  const ShapeLevelset notch = shape_levelset(set, "notch", domain_lo, domain_hi);
  const ShapeLevelset crystal = shape_levelset(set, "crystal", domain_lo, domain_hi);
  const double centre_y = 50 * um + 9 * um / std::sin(pi / 4);
  EXPECT_NEAR(notch.signed_distance(100 * um, centre_y), 9 * um, 1e-18);
  // The sharp apex is now outside the notch (in the crystal), |apex - centre| - r away.
  EXPECT_NEAR(notch.signed_distance(100 * um, 50 * um), -(centre_y - 50 * um - 9 * um), 1e-18);
  EXPECT_NEAR(crystal.signed_distance(100 * um, 50 * um), centre_y - 50 * um - 9 * um, 1e-18);
  // Far up an edge the rounding changes nothing: distance to the edge x - 100 = y - 50.
  const double x = 125 * um, y = 70 * um;
  EXPECT_NEAR(notch.signed_distance(x, y), -std::fabs((x - 100 * um) - (y - 50 * um)) / std::sqrt(2.0), 1e-18);
  // Where the arc meets the edge (tangent), 45 degrees off the downward axis from the centre.
  const double tx = 100 * um + 9 * um * std::cos(-pi / 4), ty = centre_y + 9 * um * std::sin(-pi / 4);
  EXPECT_NEAR(notch.signed_distance(tx, ty), 0.0, 1e-18);
}

TEST(Geometry, UnionOfCirclesMatchesASampledBoundary) {
  Teuchos::ParameterList g("Geometry");
  auto a = shape("circle");
  a.set("radius", 1.0);
  g.set("a", a);
  auto b = shape("circle");
  b.set("x", 1.2);
  b.set("radius", 0.8);
  g.set("b", b);
  auto both = shape("union");
  both.set("of", std::string("a, b"));
  g.set("both", both);
  // Two rectangles that share an edge: their union is one rectangle, the shared edge inside.
  auto left = shape("rectangle");
  left.set("x_low", -1.0); left.set("y_low", -1.0); left.set("x_high", 0.0); left.set("y_high", 1.0);
  g.set("left", left);
  auto right = shape("rectangle");
  right.set("x_low", 0.0); right.set("y_low", -1.0); right.set("x_high", 1.0); right.set("y_high", 1.0);
  g.set("right", right);
  auto slab = shape("union");
  slab.set("of", std::string("left,right"));
  g.set("slab", slab);
  const ShapeSet set = geometry_of(g);
  const double lo[2] = {-2, -2}, hi[2] = {3, 2};
  const ShapeLevelset lev = shape_levelset(set, "both", lo, hi);
  // The union's boundary sampled: each circle's points outside the other.
  std::vector<std::array<double, 2>> samples;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * pi * k / n;
    const double ax = std::cos(t), ay = std::sin(t), bx = 1.2 + 0.8 * std::cos(t), by = 0.8 * std::sin(t);
    if (std::hypot(ax - 1.2, ay) >= 0.8) samples.push_back({ax, ay});
    if (std::hypot(bx, by) >= 1.0) samples.push_back({bx, by});
  }
  // Sampling spacing h = 2 pi / n (radius 1): a sampled distance exceeds the true one by at
  // most h / 2 at the cusps, h^2 / 8 elsewhere.
  const double h = 2 * pi / n;
  double worst = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 50; ++i) {
      const double x = -2 + (i + 0.5) * 0.1, y = -2 + (j + 0.5) * 0.1;
      double d = 1e300;
      for (const auto& p : samples) d = std::min(d, std::hypot(x - p[0], y - p[1]));
      const bool in = std::hypot(x, y) <= 1 || std::hypot(x - 1.2, y) <= 0.8;
      const double exact = lev.signed_distance(x, y);
      EXPECT_EQ(exact > 0, in) << x << " " << y;
      EXPECT_LE(std::fabs(exact), d + 1e-14);  // the exact distance never exceeds a sampled one
      worst = std::max(worst, d - std::fabs(exact));
    }
  EXPECT_LT(worst, h);
  // The slab: the shared edge x = 0 is no boundary; near it the distance is to y = +-1.
  const ShapeLevelset s = shape_levelset(set, "slab", lo, hi);
  EXPECT_NEAR(s.signed_distance(1e-3, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(s.signed_distance(-1e-3, -0.9), 0.1, 1e-15);
  EXPECT_NEAR(s.signed_distance(0.0, 1.5), -0.5, 1e-15);
}

TEST(Geometry, PolygonMatchesItsEdges) {
  Teuchos::ParameterList g("Geometry");
  auto tri = shape("polygon");
  tri.set("vertices", std::string("0 0; 4 0; 1 3"));
  g.set("tri", tri);
  const ShapeSet set = geometry_of(g);
  const double lo[2] = {-1, -1}, hi[2] = {5, 4};
  const ShapeLevelset lev = shape_levelset(set, "tri", lo, hi);
  EXPECT_EQ(lev.pieces.size(), 3u);
  for (double x = -1; x <= 5; x += 0.37)
    for (double y = -1; y <= 4; y += 0.41) {
      const double d = std::min({reference_segment_distance(x, y, 0, 0, 4, 0), reference_segment_distance(x, y, 4, 0, 1, 3),
                                 reference_segment_distance(x, y, 1, 3, 0, 0)});
      // Inside: above the base, left of the edge 4,0 -> 1,3 (x + y < 4), right of 0,0 -> 1,3 (y < 3x).
      const bool in = y > 0 && x + y < 4 && y < 3 * x;
      EXPECT_NEAR(lev.signed_distance(x, y), in ? d : -d, 1e-14) << x << " " << y;
    }
}

TEST(Geometry, DeviceFillEqualsTheHostEvaluation) {
  const ShapeSet set = geometry_of(notched_crystal(9 * um));
  const ShapeLevelset crystal = shape_levelset(set, "crystal", domain_lo, domain_hi);
  PatchShape shape;
  shape.n[0] = 16; shape.n[1] = 8; shape.n[2] = 1;
  shape.ng[0] = 3; shape.ng[1] = 3; shape.ng[2] = 0;
  const int np = 4;
  // Patches of 16 x 8 cells of 1.25 um from the cell (48, 32) of a mesh whose lower bound is
  // the origin: x from 60 um, y from 40 um.
  CellCentres centres;
  centres.first_cell = RealView2("first_cell", np, 3);
  centres.dx = RealView2("dx", np, 3);
  auto hfirst = Kokkos::create_mirror_view(centres.first_cell);
  auto hdx = Kokkos::create_mirror_view(centres.dx);
  for (int p = 0; p < np; ++p) {
    hfirst(p, 0) = 48 + 16 * (p % 2);
    hfirst(p, 1) = 32 + 8 * (p / 2);
    hfirst(p, 2) = 0;
    for (int d = 0; d < 3; ++d) hdx(p, d) = 1.25 * um;
  }
  Kokkos::deep_copy(centres.first_cell, hfirst);
  Kokkos::deep_copy(centres.dx, hdx);
  Pack5 phi("phi", np, 2, 1, shape.total(1), shape.total(0));
  fill_signed_distance(to_device(crystal), shape, centres, phi, 1);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), phi);
  int positive = 0, negative = 0;
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < shape.total(1); ++j)
      for (int i = 0; i < shape.total(0); ++i) {
        const double x = cell_centre(0, hfirst(p, 0), i - 3, hdx(p, 0)), y = cell_centre(0, hfirst(p, 1), j - 3, hdx(p, 1));
        ASSERT_EQ(h(p, 1, 0, j, i), crystal.signed_distance(x, y));
        ASSERT_EQ(h(p, 0, 0, j, i), 0.0);  // the other component untouched
        (h(p, 1, 0, j, i) > 0 ? positive : negative)++;
      }
  EXPECT_GT(positive, 0);  // the patches straddle the notch
  EXPECT_GT(negative, 0);
}

TEST(Geometry, BadShapesNameTheShapeAndParameter) {
  auto message = [](const Teuchos::ParameterList& g) {
    try {
      geometry_of(g);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto with = [](const std::string& name, const Teuchos::ParameterList& s) {
    Teuchos::ParameterList g("Geometry");
    auto ok = shape("circle");
    ok.set("radius", 1.0);
    g.set("ok", ok);
    g.set(name, s);
    return g;
  };
  auto u = shape("union");
  u.set("of", std::string("ok, missing"));
  EXPECT_NE(message(with("u", u)).find("Geometry/u: `of` names \"missing\", which is not a shape here"), std::string::npos);
  u.set("of", std::string("ok"));
  EXPECT_NE(message(with("u", u)).find("Geometry/u: a union, intersection or difference needs at least two"), std::string::npos);
  u.set("of", std::string("ok, u"));
  EXPECT_NE(message(with("u", u)).find("Geometry/u: the shape is made of itself"), std::string::npos);
  auto c = shape("circle");
  EXPECT_NE(message(with("c", c)).find("Geometry/c: a circle needs radius > 0"), std::string::npos);
  auto p = shape("polygon");
  p.set("vertices", std::string("0 0; 1 0"));
  EXPECT_NE(message(with("p", p)).find("Geometry/p: a polygon needs at least 3 vertices (got 2)"), std::string::npos);
  p.set("vertices", std::string("0 0; 2 2; 2 0; 0 1"));
  EXPECT_NE(message(with("p", p)).find("Geometry/p: the polygon crosses itself"), std::string::npos);
  p.set("vertices", std::string("0 0; 1 0; 1 x"));
  EXPECT_NE(message(with("p", p)).find("Geometry/p/vertices: expected \"x y\" pairs separated by ';' (m), but \"1 x\""),
            std::string::npos);
  auto h = shape("half_plane");
  h.set("normal_y", 0.0);
  EXPECT_NE(message(with("h", h)).find("Geometry/h: the normal must not be zero"), std::string::npos);
  auto r = shape("rectangle");
  r.set("x_high", 1.0);
  EXPECT_NE(message(with("r", r)).find("Geometry/r: a rectangle needs x_high > x_low and y_high > y_low"), std::string::npos);
  auto v = shape("v_notch");
  v.set("opening_angle", 180.0);
  EXPECT_NE(message(with("v", v)).find("Geometry/v/opening_angle"), std::string::npos);
  auto t = shape("triangle");
  EXPECT_NE(message(with("t", t)).find("Geometry/t/type"), std::string::npos);
  auto bad_name = shape("circle");
  bad_name.set("radius", 1.0);
  EXPECT_NE(message(with("a b", bad_name)).find("Geometry/a b: a shape name may hold only"), std::string::npos);
}
