// Named shapes: consistency checks, the postfix inside-test program and the primitives'
// boundary curves.
#include "geometry/shape_set.hpp"

#include <cmath>

#include "core/error.hpp"
#include "input/param_spec.hpp"

namespace pbxshock {

namespace {
constexpr Real pi = 3.14159265358979323846;

Real cross(Real ax, Real ay, Real bx, Real by) { return ax * by - ay * bx; }

// Whether segments ab and cd share a point (touching included).
bool segments_meet(const std::array<Real, 2>& a, const std::array<Real, 2>& b, const std::array<Real, 2>& c,
                   const std::array<Real, 2>& d) {
  auto side = [](const std::array<Real, 2>& p, const std::array<Real, 2>& q, const std::array<Real, 2>& r) {
    const Real v = cross(q[0] - p[0], q[1] - p[1], r[0] - p[0], r[1] - p[1]);
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  };
  auto within = [](const std::array<Real, 2>& p, const std::array<Real, 2>& q, const std::array<Real, 2>& r) {
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  const int d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) || (d3 == 0 && within(a, b, c)) ||
         (d4 == 0 && within(a, b, d));
}

Curve segment(Real x0, Real y0, Real x1, Real y1) {
  Curve c;
  c.kind = PieceKind::segment;
  c.p0[0] = x0; c.p0[1] = y0; c.p1[0] = x1; c.p1[1] = y1;
  return c;
}

Curve arc(Real cx, Real cy, Real r, Real theta0, Real sweep) {
  Curve c;
  c.kind = PieceKind::arc;
  c.c[0] = cx; c.c[1] = cy; c.r = r; c.theta0 = theta0; c.sweep = sweep;
  return c;
}
}  // namespace

std::array<Real, 2> Curve::at(Real t) const {
  if (kind == PieceKind::segment) return {p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])};
  const Real a = theta0 + t * sweep;
  return {c[0] + r * std::cos(a), c[1] + r * std::sin(a)};
}

std::array<Real, 2> Curve::normal(Real t) const {
  if (kind == PieceKind::segment) {
    const Real ex = p1[0] - p0[0], ey = p1[1] - p0[1], len = std::hypot(ex, ey);
    return {-ey / len, ex / len};
  }
  const Real a = theta0 + t * sweep;
  return {std::cos(a), std::sin(a)};
}

Curve Curve::part(Real t0, Real t1) const {
  Curve s = *this;
  if (kind == PieceKind::segment) {
    const auto a = at(t0), b = at(t1);
    s.p0[0] = a[0]; s.p0[1] = a[1]; s.p1[0] = b[0]; s.p1[1] = b[1];
  } else {
    s.theta0 = theta0 + t0 * sweep;
    s.sweep = (t1 - t0) * sweep;
  }
  return s;
}

BoundaryPiece Curve::piece() const {
  BoundaryPiece b;
  b.kind = kind;
  // A segment's ends as stored (at(1) = p0 + (p1 - p0) may differ from p1 by round-off).
  const auto a = kind == PieceKind::segment ? std::array<Real, 2>{p0[0], p0[1]} : at(0);
  const auto e = kind == PieceKind::segment ? std::array<Real, 2>{p1[0], p1[1]} : at(1);
  b.a[0] = a[0]; b.a[1] = a[1]; b.b[0] = e[0]; b.b[1] = e[1];
  b.c[0] = c[0]; b.c[1] = c[1];
  b.r = r;
  b.sweep = sweep >= 2 * pi ? 2 * pi : sweep;
  return b;
}

ShapeSet::ShapeSet(std::vector<ShapeDefinition> shapes, const std::string& where)
    : shapes_(std::move(shapes)), where_(where) {
  for (int n = 0; n < int(shapes_.size()); ++n) {
    const std::string& name = shapes_[n].name;
    if (name.empty()) throw InputError(where_ + ": a shape needs a name");
    if (!index_.emplace(name, n).second) throw InputError(where_ + "/" + name + ": defined twice");
  }
  for (auto& s : shapes_) {
    if (s.kind == ShapeOpKind::half_plane || s.kind == ShapeOpKind::wedge) {
      const Real len = std::hypot(s.direction[0], s.direction[1]);
      if (!(len > 0))
        throw InputError(where_ + "/" + s.name + ": the " +
                         (s.kind == ShapeOpKind::wedge ? std::string("axis") : std::string("normal")) + " must not be zero");
      s.direction[0] /= len;
      s.direction[1] /= len;
    }
    check_primitive(s);
  }
  std::vector<int> state(shapes_.size(), 0);  // 0 unvisited, 1 on the path, 2 done
  for (int n = 0; n < int(shapes_.size()); ++n) check_operands(n, state);
}

void ShapeSet::check_primitive(const ShapeDefinition& s) const {
  const std::string at = where_ + "/" + s.name + ": ";
  switch (s.kind) {
    case ShapeOpKind::rectangle:
      if (!(s.box[2] > s.box[0]) || !(s.box[3] > s.box[1]))
        throw InputError(at + "a rectangle needs x_high > x_low and y_high > y_low (got x " + number_text(s.box[0]) +
                         " to " + number_text(s.box[2]) + ", y " + number_text(s.box[1]) + " to " + number_text(s.box[3]) + ")");
      break;
    case ShapeOpKind::circle:
      if (!(s.radius > 0)) throw InputError(at + "a circle needs radius > 0 (got " + number_text(s.radius) + ")");
      break;
    case ShapeOpKind::wedge:
      if (!(s.opening_angle > 0 && s.opening_angle < pi))
        throw InputError(at + "a V-notch needs an opening angle strictly between 0 and 180 degrees");
      if (!(s.rounding_radius >= 0)) throw InputError(at + "rounding_radius must be >= 0");
      break;
    case ShapeOpKind::polygon: {
      const int n = int(s.vertices.size());
      if (n < 3) throw InputError(at + "a polygon needs at least 3 vertices (got " + std::to_string(n) + ")");
      Real area2 = 0;
      for (int a = 0; a < n; ++a) {
        const auto& p = s.vertices[a];
        const auto& q = s.vertices[(a + 1) % n];
        area2 += cross(p[0], p[1], q[0], q[1]);
      }
      if (area2 == 0) throw InputError(at + "the polygon encloses no area");
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
          if (b == a + 1 || (a == 0 && b == n - 1)) continue;  // neighbours share a vertex
          if (segments_meet(s.vertices[a], s.vertices[(a + 1) % n], s.vertices[b], s.vertices[(b + 1) % n]))
            throw InputError(at + "the polygon crosses itself (edges " + std::to_string(a + 1) + " and " +
                             std::to_string(b + 1) + ")");
        }
      break;
    }
    case ShapeOpKind::union_of:
    case ShapeOpKind::intersection_of:
    case ShapeOpKind::difference_of:
      if (s.operands.size() < 2)
        throw InputError(at + "a union, intersection or difference needs at least two shapes in `of` (got " +
                         std::to_string(s.operands.size()) + ")");
      break;
    default:
      break;
  }
}

void ShapeSet::check_operands(int node, std::vector<int>& state) const {
  if (state[node] == 2) return;
  const ShapeDefinition& s = shapes_[node];
  if (state[node] == 1) throw InputError(where_ + "/" + s.name + ": the shape is made of itself (a cycle in `of`)");
  state[node] = 1;
  for (const auto& o : s.operands) {
    auto it = index_.find(o);
    if (it == index_.end()) throw InputError(where_ + "/" + s.name + ": `of` names \"" + o + "\", which is not a shape here");
    check_operands(it->second, state);
  }
  state[node] = 2;
}

void ShapeSet::emit(int node, ShapeProgram& prog) const {
  const ShapeDefinition& s = shapes_[node];
  ShapeOp op;
  op.kind = s.kind;
  switch (s.kind) {
    case ShapeOpKind::half_plane:
      op.p[0] = s.point[0]; op.p[1] = s.point[1]; op.p[2] = s.direction[0]; op.p[3] = s.direction[1];
      break;
    case ShapeOpKind::rectangle:
      for (int n = 0; n < 4; ++n) op.p[n] = s.box[n];
      break;
    case ShapeOpKind::circle:
      op.p[0] = s.point[0]; op.p[1] = s.point[1]; op.p[2] = s.radius;
      break;
    case ShapeOpKind::polygon:
      op.count = int(s.vertices.size());
      op.first_vertex = int(prog.vx.size());
      for (const auto& v : s.vertices) { prog.vx.push_back(v[0]); prog.vy.push_back(v[1]); }
      break;
    case ShapeOpKind::wedge:
      op.p[0] = s.point[0]; op.p[1] = s.point[1]; op.p[2] = s.direction[0]; op.p[3] = s.direction[1];
      op.p[4] = std::cos(0.5 * s.opening_angle);
      op.p[5] = s.rounding_radius;
      op.p[6] = std::sin(0.5 * s.opening_angle);
      break;
    default:
      for (const auto& o : s.operands) emit(index_.at(o), prog);
      op.count = int(s.operands.size());
      break;
  }
  prog.ops.push_back(op);
}

ShapeProgram ShapeSet::program(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw InputError(where_ + ": no shape named \"" + name + "\"");
  ShapeProgram prog;
  emit(it->second, prog);
  int top = 0, deepest = 0;
  for (const auto& op : prog.ops) {
    top = op.kind < ShapeOpKind::union_of ? top + 1 : top - op.count + 1;
    deepest = std::max(deepest, top);
  }
  if (deepest > max_shape_stack)
    throw InputError(where_ + "/" + name + ": the shape is nested too deeply (its test needs a stack of " +
                     std::to_string(deepest) + ", at most " + std::to_string(max_shape_stack) + ")");
  return prog;
}

void ShapeSet::collect(int node, const Real centre[2], Real reach, std::vector<Curve>& out) const {
  const ShapeDefinition& s = shapes_[node];
  switch (s.kind) {
    case ShapeOpKind::half_plane: {
      const Real nx = s.direction[0], ny = s.direction[1];
      const Real off = (centre[0] - s.point[0]) * nx + (centre[1] - s.point[1]) * ny;
      const Real fx = centre[0] - off * nx, fy = centre[1] - off * ny;  // foot of the centre
      out.push_back(segment(fx + reach * ny, fy - reach * nx, fx - reach * ny, fy + reach * nx));
      break;
    }
    case ShapeOpKind::rectangle: {
      const Real x0 = s.box[0], y0 = s.box[1], x1 = s.box[2], y1 = s.box[3];
      out.push_back(segment(x0, y0, x1, y0));
      out.push_back(segment(x1, y0, x1, y1));
      out.push_back(segment(x1, y1, x0, y1));
      out.push_back(segment(x0, y1, x0, y0));
      break;
    }
    case ShapeOpKind::circle:
      out.push_back(arc(s.point[0], s.point[1], s.radius, 0, 2 * pi));
      break;
    case ShapeOpKind::polygon:
      for (size_t a = 0; a < s.vertices.size(); ++a) {
        const auto& p = s.vertices[a];
        const auto& q = s.vertices[(a + 1) % s.vertices.size()];
        out.push_back(segment(p[0], p[1], q[0], q[1]));
      }
      break;
    case ShapeOpKind::wedge: {
      // Axis d, its left normal d_perp; edges e+- at +-h from d; outward edge normals n+-.
      const Real h = 0.5 * s.opening_angle, ch = std::cos(h), sh = std::sin(h), r = s.rounding_radius;
      const Real dx = s.direction[0], dy = s.direction[1], px = -dy, py = dx;
      const Real ax = s.point[0] + (r / sh) * dx, ay = s.point[1] + (r / sh) * dy;  // the tip arc's centre
      const Real e[2][2] = {{ch * dx + sh * px, ch * dy + sh * py}, {ch * dx - sh * px, ch * dy - sh * py}};
      const Real n[2][2] = {{ch * px - sh * dx, ch * py - sh * dy}, {-ch * px - sh * dx, -ch * py - sh * dy}};
      for (int k = 0; k < 2; ++k) {
        const Real tx = ax + r * n[k][0], ty = ay + r * n[k][1];  // where the edge leaves the arc
        const Real len = reach + std::hypot(tx - centre[0], ty - centre[1]);
        out.push_back(segment(tx, ty, tx + len * e[k][0], ty + len * e[k][1]));
      }
      if (r > 0) out.push_back(arc(ax, ay, r, std::atan2(n[0][1], n[0][0]), pi - 2 * h));
      break;
    }
    default:
      for (const auto& o : s.operands) collect(index_.at(o), centre, reach, out);
      break;
  }
}

std::vector<Curve> ShapeSet::primitive_curves(const std::string& name, const Real centre[2], Real reach) const {
  std::vector<Curve> out;
  collect(index_.at(name), centre, reach, out);
  return out;
}

}  // namespace pbxshock
