// The signed distance of a point to a composite shape, positive inside: the sign from the
// shape's postfix program, the magnitude the least distance to its boundary pieces. The one
// point function behind the levelset fill on the device and the host's own evaluations.
#pragma once
#include "levelset/boundary_piece.hpp"
#include "levelset/shape_program.hpp"

namespace pbxshock {

KOKKOS_INLINE_FUNCTION Real signed_distance_at(const ShapeOp* ops, int n_ops, const Real* vx, const Real* vy,
                                               const BoundaryPiece* pieces, int n_pieces, Real x, Real y) {
  Real d = 1e300;  // beyond any distance; a shape always has a boundary piece
  for (int n = 0; n < n_pieces; ++n) d = math::fmin(d, piece_distance(pieces[n], x, y));
  return program_inside(ops, n_ops, vx, vy, x, y) ? d : -d;
}

}  // namespace pbxshock
