// Whether a point lies inside a composite shape, evaluated from a postfix program of shape
// operations (primitives push a bool, CSG operations pop their operands): one flat POD array
// that host and device read alike. The host builds it from the deck's shape tree
// (src/geometry/shape_set.hpp); the signed-distance fill uses it for the sign, the boundary
// construction for classifying boundary pieces. Shapes are planar (x, y); in 3D they are
// extruded along z.
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class ShapeOpKind : int {
  half_plane = 0,  // p: point (0, 1), outward unit normal (2, 3); inside: (x - p).n <= 0
  rectangle = 1,   // p: x_low, y_low, x_high, y_high
  circle = 2,      // p: centre (0, 1), radius 2
  polygon = 3,     // vertices [first, first + count) of the program's vertex arrays
  wedge = 4,       // p: apex (0, 1), unit axis (2, 3), cos(half opening) 4, rounding radius 5,
                   //    sin(half opening) 6; the apex is the sharp wedge's (see wedge_inside)
  union_of = 5,    // the last `count` results, or-ed
  intersection_of = 6,
  difference_of = 7  // the first of the last `count` results, less each of the others
};

struct ShapeOp {
  ShapeOpKind kind = ShapeOpKind::circle;
  int count = 0;        // CSG: operands; polygon: vertices
  int first_vertex = 0; // polygon
  Real p[7] = {0, 0, 0, 0, 0, 0, 0};
};

// Deepest operand stack a program may need; the host refuses deeper trees.
constexpr int max_shape_stack = 32;

// A V-notch: the wedge of points within half the opening angle of the axis, seen from the
// apex. With a rounding radius r > 0 its tip is a circular arc of radius r tangent to both
// edges: the set of points within r of the sharp wedge whose apex moves r / sin(half) along
// the axis (a convex wedge's offset, so both the set and its distance are exact).
KOKKOS_INLINE_FUNCTION Real distance_outside_wedge(Real ax, Real ay, Real dx, Real dy, Real cos_h, Real sin_h,
                                                   Real x, Real y) {
  const Real vx = x - ax, vy = y - ay;
  const Real along = vx * dx + vy * dy;
  const Real across = math::fabs(-vx * dy + vy * dx);  // distance from the axis line
  // Inside the sharp wedge: the angle to the axis is at most the half opening.
  if (along * sin_h >= across * cos_h) return 0;
  // Otherwise the nearer edge ray (at +-half from the axis): its foot, or the apex.
  const Real t = along * cos_h + across * sin_h;  // projection on the nearer edge direction
  if (t <= 0) return math::sqrt(vx * vx + vy * vy);
  return math::fabs(along * sin_h - across * cos_h);
}

KOKKOS_INLINE_FUNCTION bool wedge_inside(const ShapeOp& op, Real x, Real y) {
  const Real r = op.p[5], cos_h = op.p[4], sin_h = op.p[6];
  const Real shift = r > 0 ? r / sin_h : 0;
  const Real ax = op.p[0] + shift * op.p[2], ay = op.p[1] + shift * op.p[3];
  return distance_outside_wedge(ax, ay, op.p[2], op.p[3], cos_h, sin_h, x, y) <= r;
}

// Even-odd rule (crossing number): exact for a simple polygon, boundary points excepted.
KOKKOS_INLINE_FUNCTION bool polygon_inside(const ShapeOp& op, const Real* vx, const Real* vy, Real x, Real y) {
  bool in = false;
  const int n = op.count, f = op.first_vertex;
  for (int a = 0, b = n - 1; a < n; b = a++) {
    const Real xa = vx[f + a], ya = vy[f + a], xb = vx[f + b], yb = vy[f + b];
    if ((ya > y) != (yb > y) && x < xa + (y - ya) * (xb - xa) / (yb - ya)) in = !in;
  }
  return in;
}

KOKKOS_INLINE_FUNCTION bool primitive_inside(const ShapeOp& op, const Real* vx, const Real* vy, Real x, Real y) {
  switch (op.kind) {
    case ShapeOpKind::half_plane: return (x - op.p[0]) * op.p[2] + (y - op.p[1]) * op.p[3] <= 0;
    case ShapeOpKind::rectangle: return x >= op.p[0] && x <= op.p[2] && y >= op.p[1] && y <= op.p[3];
    case ShapeOpKind::circle:
      return (x - op.p[0]) * (x - op.p[0]) + (y - op.p[1]) * (y - op.p[1]) <= op.p[2] * op.p[2];
    case ShapeOpKind::polygon: return polygon_inside(op, vx, vy, x, y);
    case ShapeOpKind::wedge: return wedge_inside(op, x, y);
    default: return false;
  }
}

// ops[0, n_ops) in postfix order; vx, vy: the polygon vertices of the whole program.
KOKKOS_INLINE_FUNCTION bool program_inside(const ShapeOp* ops, int n_ops, const Real* vx, const Real* vy, Real x, Real y) {
  bool stack[max_shape_stack];
  int top = 0;
  for (int o = 0; o < n_ops; ++o) {
    const ShapeOp& op = ops[o];
    if (op.kind < ShapeOpKind::union_of) {
      stack[top++] = primitive_inside(op, vx, vy, x, y);
      continue;
    }
    const int first = top - op.count;
    bool result = stack[first];
    for (int s = first + 1; s < top; ++s) {
      if (op.kind == ShapeOpKind::union_of) result = result || stack[s];
      else if (op.kind == ShapeOpKind::intersection_of) result = result && stack[s];
      else result = result && !stack[s];
    }
    top = first;
    stack[top++] = result;
  }
  return top > 0 && stack[0];
}

}  // namespace pbxshock
