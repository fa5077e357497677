// A piece of a shape's boundary in the plane (a segment or a circular arc) and the exact
// Euclidean distance from a point to it. A composite shape's boundary is a list of such pieces
// (src/geometry/composite_boundary.hpp), so the distance to it is exact everywhere, corners
// included, which min/max combinations of signed distances are not (they are wrong outside a
// union's or a difference's concave corners).
#pragma once
#include "core/types.hpp"

namespace pbxshock {

enum class PieceKind : int { segment = 0, arc = 1 };

struct BoundaryPiece {
  PieceKind kind = PieceKind::segment;
  Real a[2] = {0, 0};  // segment: first end; arc: start point (counter-clockwise)
  Real b[2] = {0, 0};  // segment: second end; arc: end point
  Real c[2] = {0, 0};  // arc: centre
  Real r = 0;          // arc: radius
  Real sweep = 0;      // arc: angle from a to b, counter-clockwise, in (0, 2 pi]; 2 pi: full circle
};

KOKKOS_INLINE_FUNCTION Real point_distance(Real x, Real y, const Real p[2]) {
  return math::sqrt((x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]));
}

KOKKOS_INLINE_FUNCTION Real segment_distance(const BoundaryPiece& s, Real x, Real y) {
  const Real ex = s.b[0] - s.a[0], ey = s.b[1] - s.a[1];
  const Real len2 = ex * ex + ey * ey;
  Real t = len2 > 0 ? ((x - s.a[0]) * ex + (y - s.a[1]) * ey) / len2 : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const Real px = s.a[0] + t * ex, py = s.a[1] + t * ey;
  return math::sqrt((x - px) * (x - px) + (y - py) * (y - py));
}

// Whether direction v lies within the arc's angular range, from (a - c) counter-clockwise by
// `sweep`: by cross products, which need no angle functions and are exact at the ends.
KOKKOS_INLINE_FUNCTION bool in_arc_range(const BoundaryPiece& s, Real vx, Real vy) {
  constexpr Real two_pi = 6.283185307179586476925;
  if (s.sweep >= two_pi) return true;
  const Real sx = s.a[0] - s.c[0], sy = s.a[1] - s.c[1];
  const Real ex = s.b[0] - s.c[0], ey = s.b[1] - s.c[1];
  const Real from_start = sx * vy - sy * vx;  // > 0: v is counter-clockwise of the start
  const Real to_end = vx * ey - vy * ex;      // > 0: the end is counter-clockwise of v
  constexpr Real pi = 3.14159265358979323846;
  if (s.sweep <= pi) return from_start >= 0 && to_end >= 0;
  return !(from_start < 0 && to_end < 0);
}

KOKKOS_INLINE_FUNCTION Real arc_distance(const BoundaryPiece& s, Real x, Real y) {
  const Real vx = x - s.c[0], vy = y - s.c[1];
  const Real rho = math::sqrt(vx * vx + vy * vy);
  if (rho == 0) return s.r;  // the centre: every point of the arc is at r
  if (in_arc_range(s, vx, vy)) return math::fabs(rho - s.r);
  return math::fmin(point_distance(x, y, s.a), point_distance(x, y, s.b));
}

KOKKOS_INLINE_FUNCTION Real piece_distance(const BoundaryPiece& s, Real x, Real y) {
  return s.kind == PieceKind::segment ? segment_distance(s, x, y) : arc_distance(s, x, y);
}

}  // namespace pbxshock
