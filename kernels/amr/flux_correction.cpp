// The flux correction's two device passes: the mean of a fine patch's face fluxes over each
// coarse face (for another rank, or read in place on this one), and the replacement of the
// coarse face flux in the coarse cell's rate (amr/flux_correction.hpp).
#include "amr/flux_correction.hpp"

#include "amr/face_axes.hpp"
#include "core/par_for.hpp"

namespace pbxshock {

namespace {

// The mean of the 2^(dim-1) fine faces (equal areas) that make up one coarse face, lowest at
// (a, b). Both the local and the remote path go through it, so a coarse patch's correction is
// the same bits whichever rank its fine neighbour lives on.
KOKKOS_INLINE_FUNCTION Real fine_face_mean(const Pack5& f, int dim, int dir, int p, int side, int v, int a, int b) {
  const int na = face_axis_a(dir) < dim ? 2 : 1, nb = face_axis_b(dir) < dim ? 2 : 1;
  Real sum = 0;
  for (int tb = 0; tb < nb; ++tb)
    for (int ta = 0; ta < na; ++ta) sum += f(p, side, v, a + ta, b + tb);
  return sum * (Real(1) / Real(na * nb));
}

}  // namespace

void pack_fine_face_means(const IntView2& send_entries, const BoundaryFaces& faces, int dim, int nv,
                          const RealView1& buffer) {
  const Pack5 f0 = faces.dir[0], f1 = faces.dir[1], f2 = faces.dir[2];
  par_for_1d("pack_fine_face_means", long(send_entries.extent(0)), KOKKOS_LAMBDA(const long n) {
    const int dir = send_entries(n, flux_send_col::dir);
    const Pack5& f = dir == 0 ? f0 : dir == 1 ? f1 : f2;
    for (int v = 0; v < nv; ++v)
      buffer(n * nv + v) = fine_face_mean(f, dim, dir, send_entries(n, flux_send_col::patch),
                                          send_entries(n, flux_send_col::side), v, send_entries(n, flux_send_col::a),
                                          send_entries(n, flux_send_col::b));
  });
}

void correct_coarse_fine_rates(const FluxCorrectionMap& map, const BoundaryFaces& faces, const TransportedVariables& tv,
                               const PatchShape& shape, const RealView2& dx, const Pack5& du) {
  const IntView2 e = map.entries;
  const RealView1 recv = map.recv_buffer;
  const PatchShape s = shape;
  const int nv = tv.count, dim = shape.dim;
  for (int d = 0; d < dim; ++d) {
    const long first = map.dir_offset[d], count = map.dir_offset[d + 1] - first;
    const Pack5 f = faces.dir[d];
    par_for_1d("correct_coarse_fine_rates", count, KOKKOS_LAMBDA(const long m) {
      const long n = first + m;
      const int p = e(n, flux_fix_col::dst_patch), side = e(n, flux_fix_col::side);
      const int a = e(n, flux_fix_col::a), b = e(n, flux_fix_col::b), src = e(n, flux_fix_col::src_patch);
      const int src_a = e(n, flux_fix_col::src_a), src_b = e(n, flux_fix_col::src_b);
      int idx[3];
      idx[d] = side == 0 ? s.begin(d) : s.end(d) - 1;
      idx[face_axis_a(d)] = a + s.ng[face_axis_a(d)];
      idx[face_axis_b(d)] = b + s.ng[face_axis_b(d)];
      // Low face: du = -(F_right - F_low) / dx gains F_low's change; a high face loses it.
      const Real scale = (side == 0 ? Real(1) : Real(-1)) / dx(p, d);
      for (int v = 0; v < nv; ++v) {
        const Real fine = src == remote_flux_source ? recv(long(src_a) * nv + v)
                                                    : fine_face_mean(f, dim, d, src, 1 - side, v, src_a, src_b);
        du(p, tv.var[v], idx[2], idx[1], idx[0]) += scale * (fine - f(p, side, v, a, b));
      }
    });
  }
}

}  // namespace pbxshock
