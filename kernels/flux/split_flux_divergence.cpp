// The ENO3 / local Lax-Friedrichs flux divergence as one "pencil" kernel per direction: each
// thread walks one line of cells along DIR with a six-cell window, so every cell's primitive
// state and physical flux are computed once, and each face flux is used for both of its cells
// straight from registers. This replaced a three-kernel version (cell fluxes, face fluxes,
// divergence through scratch packs) that was 1.5x slower (perf/RESULTS.md).
#include "flux/split_flux_divergence.hpp"

#include "core/variables.hpp"
#include "flux/euler_flux.hpp"
#include "recon/eno3.hpp"

namespace pbxshock {

namespace {
// The box of line starts: interior in the transverse directions, one entry along DIR.
IndexBox pencil_starts(int np, const PatchShape& s, int dir) {
  IndexBox b = interior_box(np, s);
  if (dir == 0) b.i1 = b.i0 + 1;
  if (dir == 1) b.j1 = b.j0 + 1;
  if (dir == 2) b.k1 = b.k0 + 1;
  return b;
}
}  // namespace

template <int DIR>
void add_flux_divergence(const EosParams& eos, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, const Pack5& du, bool accumulate) {
  constexpr int nv = cons::count;
  constexpr int width = 6;  // cells i-3..i+2 feed the face i-1/2
  const int np = int(u.extent(0));
  const int first = shape.begin(DIR), last = shape.end(DIR);  // interior cells [first, last)
  const Real bias = scheme.eno3_bias;

  par_for("flux_divergence", pencil_starts(np, shape, DIR), KOKKOS_LAMBDA(int p, int k0, int j0, int i0) {
    Real q[width][nv], f[width][nv], speed[width];
    // Loads cell n along the line into window slot `slot`: state, physical flux, signal speed.
    auto load = [&](int slot, int n) {
      const int k = DIR == 2 ? n : k0, j = DIR == 1 ? n : j0, i = DIR == 0 ? n : i0;
      for (int v = 0; v < nv; ++v) q[slot][v] = u(p, v, k, j, i);
      const Primitive w = primitive_from_conserved(eos, q[slot]);
      euler_flux<DIR>(w, q[slot], f[slot]);
      speed[slot] = signal_speed<DIR>(w);
    };
    for (int s = 0; s < width; ++s) load(s, first - 3 + s);
    const Real inv_dx = 1.0 / dx(p, DIR);
    Real left_face[nv];
    for (int n = first; n <= last; ++n) {  // face n - 1/2
      Real alpha = 0;
      for (int s = 0; s < width; ++s) alpha = speed[s] > alpha ? speed[s] : alpha;
      for (int v = 0; v < nv; ++v) {
        Real plus[width], minus[width];
        for (int s = 0; s < width; ++s) {
          plus[s] = 0.5 * (f[s][v] + alpha * q[s][v]);
          minus[s] = 0.5 * (f[s][v] - alpha * q[s][v]);
        }
        // f+ from cells n-3..n+1 (centred on n-1); f- from n+2..n-2 (centred on n, mirrored).
        const Real face = eno3_right_face(plus[0], plus[1], plus[2], plus[3], plus[4], bias) +
                          eno3_right_face(minus[5], minus[4], minus[3], minus[2], minus[1], bias);
        if (n > first) {
          const int c = n - 1;
          const int k = DIR == 2 ? c : k0, j = DIR == 1 ? c : j0, i = DIR == 0 ? c : i0;
          const Real d = -(face - left_face[v]) * inv_dx;
          du(p, v, k, j, i) = accumulate ? du(p, v, k, j, i) + d : d;
        }
        left_face[v] = face;
      }
      if (n == last) break;
      // Slide the window one cell along the line.
      for (int s = 0; s < width - 1; ++s) {
        for (int v = 0; v < nv; ++v) {
          q[s][v] = q[s + 1][v];
          f[s][v] = f[s + 1][v];
        }
        speed[s] = speed[s + 1];
      }
      load(width - 1, n + 3);
    }
  });
}

template void add_flux_divergence<0>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);
template void add_flux_divergence<1>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);
template void add_flux_divergence<2>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);

}  // namespace pbxshock
