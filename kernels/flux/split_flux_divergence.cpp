// Kernels of the ENO3 / local Lax-Friedrichs flux divergence, instantiated for x, y and z.
#include "flux/split_flux_divergence.hpp"

#include "core/shift.hpp"
#include "core/variables.hpp"
#include "flux/euler_flux.hpp"
#include "recon/eno3.hpp"

namespace pbxshock {

FluxScratch allocate_flux_scratch(int np, int nvar, const PatchShape& s) {
  FluxScratch f;
  const auto noinit = [](const char* name) { return Kokkos::ViewAllocateWithoutInitializing(name); };
  f.cell_flux = Pack5(noinit("cell_flux"), np, nvar, s.total(2), s.total(1), s.total(0));
  f.cell_speed = Pack4(noinit("cell_speed"), np, s.total(2), s.total(1), s.total(0));
  f.face_flux = Pack5(noinit("face_flux"), np, nvar, s.total(2), s.total(1), s.total(0));
  return f;
}

namespace {
// Index box: interior in the transverse directions; [lo, hi) along DIR.
IndexBox box_along(int np, const PatchShape& s, int dir, int lo, int hi) {
  IndexBox b = interior_box(np, s);
  if (dir == 0) { b.i0 = lo; b.i1 = hi; }
  if (dir == 1) { b.j0 = lo; b.j1 = hi; }
  if (dir == 2) { b.k0 = lo; b.k1 = hi; }
  return b;
}
}  // namespace

template <int DIR>
void add_flux_divergence(const EosParams& eos, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, FluxScratch& scratch, const Pack5& du,
                         bool accumulate) {
  constexpr int nv = cons::count;
  const int np = int(u.extent(0));
  const Pack5 cf = scratch.cell_flux, ff = scratch.face_flux;
  const Pack4 cs = scratch.cell_speed;
  const Real bias = scheme.eno3_bias;

  // 1. Physical flux and signal speed at every cell along DIR, ghosts included.
  par_for("cell_flux", box_along(np, shape, DIR, 0, shape.total(DIR)),
          KOKKOS_LAMBDA(int p, int k, int j, int i) {
            Real q[nv], f[nv];
            for (int v = 0; v < nv; ++v) q[v] = u(p, v, k, j, i);
            const Primitive w = primitive_from_conserved(eos, q);
            euler_flux<DIR>(w, q, f);
            for (int v = 0; v < nv; ++v) cf(p, v, k, j, i) = f[v];
            cs(p, k, j, i) = signal_speed<DIR>(w);
          });

  // 2. Numerical flux at face i-1/2 (stored at i) from f+- = (F +- alpha q)/2, with alpha the
  //    largest signal speed over the six cells the face's two stencils touch.
  par_for("face_flux", box_along(np, shape, DIR, shape.begin(DIR), shape.end(DIR) + 1),
          KOKKOS_LAMBDA(int p, int k, int j, int i) {
            Real alpha = 0;
            for (int s = -3; s <= 2; ++s) alpha = math::fmax(alpha, shifted4<DIR>(cs, p, k, j, i, s));
            for (int v = 0; v < nv; ++v) {
              Real fp[5], fm[5];
              for (int s = 0; s < 5; ++s) {
                // fp: cells i-3..i+1 (centred on i-1); fm: cells i+2..i-2 (centred on i, mirrored)
                fp[s] = 0.5 * (shifted<DIR>(cf, p, v, k, j, i, s - 3) + alpha * shifted<DIR>(u, p, v, k, j, i, s - 3));
                fm[s] = 0.5 * (shifted<DIR>(cf, p, v, k, j, i, 2 - s) - alpha * shifted<DIR>(u, p, v, k, j, i, 2 - s));
              }
              ff(p, v, k, j, i) = eno3_right_face(fp[0], fp[1], fp[2], fp[3], fp[4], bias) +
                                  eno3_right_face(fm[0], fm[1], fm[2], fm[3], fm[4], bias);
            }
          });

  // 3. Conservative divergence over the interior.
  par_for("flux_divergence", interior_box(np, shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    const Real inv_dx = 1.0 / dx(p, DIR);
    for (int v = 0; v < nv; ++v) {
      const Real d = -(shifted<DIR>(ff, p, v, k, j, i, 1) - ff(p, v, k, j, i)) * inv_dx;
      du(p, v, k, j, i) = accumulate ? du(p, v, k, j, i) + d : d;
    }
  });
}

template void add_flux_divergence<0>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, FluxScratch&, const Pack5&, bool);
template void add_flux_divergence<1>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, FluxScratch&, const Pack5&, bool);
template void add_flux_divergence<2>(const EosParams&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, FluxScratch&, const Pack5&, bool);

}  // namespace pbxshock
