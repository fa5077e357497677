// Cutting primitives' boundary curves at their meeting points and keeping the parts that bound
// the composite shape.
#include "geometry/composite_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "levelset/signed_distance.hpp"

namespace pbxshock {

namespace {
constexpr Real pi = 3.14159265358979323846;
constexpr Real parameter_slack = 1e-12;  // a meeting point at t = -1e-12 still counts as an end

using Point = std::array<Real, 2>;

// The parameter of point q on curve c, assumed to lie on its line or circle; outside
// [-slack, 1 + slack] when q is beyond the curve's ends.
Real parameter_of(const Curve& c, const Point& q) {
  if (c.kind == PieceKind::segment) {
    const Real ex = c.p1[0] - c.p0[0], ey = c.p1[1] - c.p0[1];
    return ((q[0] - c.p0[0]) * ex + (q[1] - c.p0[1]) * ey) / (ex * ex + ey * ey);
  }
  Real a = std::atan2(q[1] - c.c[1], q[0] - c.c[0]) - c.theta0;
  a = std::fmod(a, 2 * pi);
  if (a < 0) a += 2 * pi;
  // Just before the start is also just past a full circle's end: take the nearer reading.
  if (a > 2 * pi - 1e-12) a = c.sweep >= 2 * pi ? 2 * pi : a - 2 * pi;
  return a / c.sweep;
}

bool on_curve(const Curve& c, const Point& q) {
  const Real t = parameter_of(c, q);
  return t >= -parameter_slack && t <= 1 + parameter_slack;
}

// The points where the line or circle of `a` meets that of `b` (not yet limited to the curves).
std::vector<Point> carrier_meetings(const Curve& a, const Curve& b) {
  std::vector<Point> pts;
  auto line_circle = [&](const Curve& s, const Curve& c) {
    const Real ex = s.p1[0] - s.p0[0], ey = s.p1[1] - s.p0[1];
    const Real fx = s.p0[0] - c.c[0], fy = s.p0[1] - c.c[1];
    const Real A = ex * ex + ey * ey, B = 2 * (fx * ex + fy * ey), C = fx * fx + fy * fy - c.r * c.r;
    const Real disc = B * B - 4 * A * C;
    if (disc < 0) return;
    const Real root = std::sqrt(disc);
    for (Real t : {(-B - root) / (2 * A), (-B + root) / (2 * A)}) pts.push_back({s.p0[0] + t * ex, s.p0[1] + t * ey});
  };
  if (a.kind == PieceKind::segment && b.kind == PieceKind::segment) {
    const Real ex = a.p1[0] - a.p0[0], ey = a.p1[1] - a.p0[1];
    const Real fx = b.p1[0] - b.p0[0], fy = b.p1[1] - b.p0[1];
    const Real den = ex * fy - ey * fx;
    const Real gx = b.p0[0] - a.p0[0], gy = b.p0[1] - a.p0[1];
    const Real scale = std::sqrt((ex * ex + ey * ey) * (fx * fx + fy * fy));
    if (std::fabs(den) > 1e-14 * scale) {
      const Real t = (gx * fy - gy * fx) / den;
      pts.push_back({a.p0[0] + t * ex, a.p0[1] + t * ey});
    } else if (std::fabs(gx * ey - gy * ex) <= 1e-14 * scale) {
      // Collinear: the overlap's ends are b's ends (those on a) and a's (those on b).
      pts.push_back({b.p0[0], b.p0[1]});
      pts.push_back({b.p1[0], b.p1[1]});
      pts.push_back({a.p0[0], a.p0[1]});
      pts.push_back({a.p1[0], a.p1[1]});
    }
  } else if (a.kind == PieceKind::segment) {
    line_circle(a, b);
  } else if (b.kind == PieceKind::segment) {
    line_circle(b, a);
  } else {
    const Real dx = b.c[0] - a.c[0], dy = b.c[1] - a.c[1], d = std::hypot(dx, dy);
    if (d == 0) {
      if (a.r == b.r)  // the same circle: the overlap's ends
        for (const Curve* c : {&a, &b})
          for (Real t : {0.0, 1.0}) pts.push_back(c->at(t));
      return pts;
    }
    if (d > a.r + b.r || d < std::fabs(a.r - b.r)) return pts;
    const Real along = (a.r * a.r - b.r * b.r + d * d) / (2 * d);
    const Real h = std::sqrt(std::max(0.0, a.r * a.r - along * along));
    const Real mx = a.c[0] + along * dx / d, my = a.c[1] + along * dy / d;
    pts.push_back({mx - h * dy / d, my + h * dx / d});
    pts.push_back({mx + h * dy / d, my - h * dx / d});
  }
  return pts;
}
}  // namespace

std::vector<Real> meeting_parameters(const Curve& a, const Curve& b) {
  std::vector<Real> ts;
  for (const Point& q : carrier_meetings(a, b))
    if (on_curve(a, q) && on_curve(b, q)) ts.push_back(std::min(1.0, std::max(0.0, parameter_of(a, q))));
  return ts;
}

std::vector<BoundaryPiece> composite_boundary(const ShapeProgram& shape, const std::vector<Curve>& curves, Real scale) {
  const Real step = 1e-9 * scale, shortest = 1e-12 * scale;
  std::vector<BoundaryPiece> pieces;
  for (size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    std::vector<Real> ts = {0.0, 1.0};
    for (size_t j = 0; j < curves.size(); ++j)
      if (j != i)
        for (Real t : meeting_parameters(c, curves[j])) ts.push_back(t);
    std::sort(ts.begin(), ts.end());
    const Real length = c.kind == PieceKind::segment ? std::hypot(c.p1[0] - c.p0[0], c.p1[1] - c.p0[1]) : c.r * c.sweep;
    for (size_t k = 0; k + 1 < ts.size(); ++k) {
      if ((ts[k + 1] - ts[k]) * length < shortest) continue;
      const Real mid = 0.5 * (ts[k] + ts[k + 1]);
      const Point m = c.at(mid), n = c.normal(mid);
      const bool plus = shape.inside(m[0] + step * n[0], m[1] + step * n[1]);
      const bool minus = shape.inside(m[0] - step * n[0], m[1] - step * n[1]);
      if (plus != minus) pieces.push_back(c.part(ts[k], ts[k + 1]).piece());
    }
  }
  return pieces;
}

Real ShapeLevelset::signed_distance(Real x, Real y) const {
  return signed_distance_at(program.ops.data(), int(program.ops.size()), program.vx.data(), program.vy.data(),
                            pieces.data(), int(pieces.size()), x, y);
}

ShapeLevelset shape_levelset(const ShapeSet& set, const std::string& name, const Real lo[2], const Real hi[2]) {
  ShapeLevelset s;
  s.program = set.program(name);
  const Real centre[2] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])};
  const Real diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  // Lines and rays are cut far beyond the box: a point in the box has its nearest point of a
  // line within a diagonal of the centre's foot on it.
  s.pieces = composite_boundary(s.program, set.primitive_curves(name, centre, 4 * diagonal), diagonal);
  return s;
}

}  // namespace pbxshock
