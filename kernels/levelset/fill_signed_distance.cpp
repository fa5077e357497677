// The signed-distance fill kernel.
#include "levelset/fill_signed_distance.hpp"

#include "core/par_for.hpp"

namespace pbxshock {

void fill_signed_distance(const DeviceShape& s, const PatchShape& shape, const CellCentres& centres, const Pack5& phi,
                          int component) {
  const auto ops = s.ops;
  const auto vx = s.vx, vy = s.vy;
  const auto pieces = s.pieces;
  const int n_ops = int(ops.extent(0)), n_pieces = int(pieces.extent(0));
  const int ng0 = shape.ng[0], ng1 = shape.ng[1];
  const IndexBox all{int(phi.extent(0)), 0, shape.total(2), 0, shape.total(1), 0, shape.total(0), IntView1()};
  par_for("fill_signed_distance", all, KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real x = centres.at(p, 0, i - ng0);
    const Real y = centres.at(p, 1, j - ng1);
    phi(p, component, k, j, i) = signed_distance_at(ops.data(), n_ops, vx.data(), vy.data(), pieces.data(), n_pieces, x, y);
  });
}

}  // namespace pbxshock
