// The ENO3 / local Lax-Friedrichs flux divergence as one "pencil" kernel per direction: each
// thread walks LANES neighbouring lines of cells along DIR together, with a six-cell window,
// so every cell's primitive state and physical flux are computed once and each face flux
// serves both of its cells from registers. The lane loops are innermost so the compiler
// vectorises them (in the y and z sweeps the lanes are neighbouring i, contiguous in memory).
// Measured against the scalar pencil and a three-kernel version in perf/RESULTS.md.
#include "flux/split_flux_divergence.hpp"

#include "core/variables.hpp"
#include "flux/material_flux.hpp"
#include "recon/eno3.hpp"

namespace pbxshock {

namespace {

constexpr int exact_variable_count_limit = 15;

// Lanes run along i for the y and z sweeps, along j for the x sweep.
constexpr int lane_dir(int dir) { return dir == 0 ? 1 : 0; }

// The box of line starts: interior in the transverse directions (one start per LANES lines
// along the lane direction), one entry along DIR.
IndexBox pencil_starts(int np, const PatchShape& s, int dir, int lanes) {
  IndexBox b = interior_box(np, s);
  if (dir == 0) b.i1 = b.i0 + 1;
  if (dir == 1) b.j1 = b.j0 + 1;
  if (dir == 2) b.k1 = b.k0 + 1;
  const int ld = lane_dir(dir);
  int& lo = ld == 0 ? b.i0 : b.j0;
  int& hi = ld == 0 ? b.i1 : b.j1;
  hi = lo + (hi - lo) / lanes;  // start index s stands for lines lo + (s - lo) * lanes ...
  return b;
}

// NVMAX sizes the register window. Up to exact_variable_count_limit it is the material's exact
// variable count (5 fluid, 9 solid, 13 reacting solid in 2D), so the variable loops unroll:
// 1.4x faster than a runtime count on the 13-variable HMX step (perf/RESULTS.md). Larger
// windows hold a runtime count nvar <= NVMAX.
template <int DIR, int LANES, int NVMAX, bool GAS = false>
void launch(const FluxModel& mat, Real bias, const PatchShape& shape, const Pack5& u, const RealView2& dx,
            const Pack5& du, bool accumulate) {
  constexpr int nvmax = NVMAX;
  const int nvar = mat.vars.nvar;
  constexpr int width = 6;  // cells n-3..n+2 feed the face n-1/2
  constexpr int LD = lane_dir(DIR);
  const int np = int(u.extent(0));
  const int first = shape.begin(DIR), last = shape.end(DIR);  // interior cells [first, last)
  const int lane0 = shape.begin(LD);

  par_for("flux_divergence", pencil_starts(np, shape, DIR, LANES), KOKKOS_LAMBDA(int p, int ks, int js, int is) {
    // Index of cell n along DIR in lane l.
    auto cell = [&](int n, int l, int& k, int& j, int& i) {
      k = ks; j = js; i = is;
      if constexpr (LD == 0) i = lane0 + (is - lane0) * LANES + l;
      else j = lane0 + (js - lane0) * LANES + l;
      if constexpr (DIR == 0) i = n;
      else if constexpr (DIR == 1) j = n;
      else k = n;
    };
    const int nv = NVMAX <= exact_variable_count_limit ? NVMAX : nvar;
    Real q[width][nvmax][LANES], f[width][nvmax][LANES], speed[width][LANES];
    auto load = [&](int slot, int n) {
      for (int l = 0; l < LANES; ++l) {
        int k, j, i;
        cell(n, l, k, j, i);
        Real qc[nvmax], fc[nvmax];
        for (int v = 0; v < nv; ++v) qc[v] = u(p, v, k, j, i);
        const Primitive w = primitive_from_conserved<GAS, NVMAX>(mat, qc);
        material_flux<DIR>(w, qc, nv, fc);
        for (int v = 0; v < nv; ++v) {
          q[slot][v][l] = qc[v];
          f[slot][v][l] = fc[v];
        }
        speed[slot][l] = signal_speed<DIR>(w);
      }
    };
    for (int s = 0; s < width; ++s) load(s, first - 3 + s);
    const Real inv_dx = 1.0 / dx(p, DIR);
    Real left_face[nvmax][LANES];
    for (int n = first; n <= last; ++n) {  // face n - 1/2
      Real alpha[LANES];
      for (int l = 0; l < LANES; ++l) {
        alpha[l] = 0;
        for (int s = 0; s < width; ++s) alpha[l] = speed[s][l] > alpha[l] ? speed[s][l] : alpha[l];
      }
      for (int v = 0; v < nv; ++v) {
        Real face[LANES];
        for (int l = 0; l < LANES; ++l) {
          Real plus[width], minus[width];
          for (int s = 0; s < width; ++s) {
            plus[s] = 0.5 * (f[s][v][l] + alpha[l] * q[s][v][l]);
            minus[s] = 0.5 * (f[s][v][l] - alpha[l] * q[s][v][l]);
          }
          // f+ from cells n-3..n+1 (centred on n-1); f- from n+2..n-2 (centred on n, mirrored).
          face[l] = eno3_right_face(plus[0], plus[1], plus[2], plus[3], plus[4], bias) +
                    eno3_right_face(minus[5], minus[4], minus[3], minus[2], minus[1], bias);
        }
        if (n > first)
          for (int l = 0; l < LANES; ++l) {
            int k, j, i;
            cell(n - 1, l, k, j, i);
            const Real d = -(face[l] - left_face[v][l]) * inv_dx;
            du(p, v, k, j, i) = accumulate ? du(p, v, k, j, i) + d : d;
          }
        for (int l = 0; l < LANES; ++l) left_face[v][l] = face[l];
      }
      if (n == last) break;
      // Slide the window one cell along the lines.
      for (int s = 0; s < width - 1; ++s) {
        for (int v = 0; v < nv; ++v)
          for (int l = 0; l < LANES; ++l) {
            q[s][v][l] = q[s + 1][v][l];
            f[s][v][l] = f[s + 1][v][l];
          }
        for (int l = 0; l < LANES; ++l) speed[s][l] = speed[s + 1][l];
      }
      load(width - 1, n + 3);
    }
  });
}

}  // namespace

template <int DIR>
void add_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, const Pack5& du, bool accumulate) {
  // Lanes must tile the patch's extent along the lane direction; a GPU build uses one lane
  // per thread (its parallelism comes from the threads, and registers are scarce).
  const int extent = shape.n[lane_dir(DIR)];
#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP)
  const bool wide = false;
#else
  const bool wide = extent % 4 == 0;
#endif
  const int nvar = mat.vars.nvar;
  const Real b = scheme.eno3_bias;
  const FluxModel fm = flux_model(mat);
  // Exact counts of the layouts in use: fluid 5; one branch 9 (2D) / 11 (3D); with species
  // 13 / 15.
  if (nvar == cons::count && is_gas(mat.eos.kind)) {
    if (wide) launch<DIR, 4, cons::count, true>(fm, b, shape, u, dx, du, accumulate);
    else launch<DIR, 1, cons::count, true>(fm, b, shape, u, dx, du, accumulate);
    return;
  }
  switch (nvar) {
#define PBX_FLUX_EXACT(N)                                               \
  case N:                                                               \
    if (wide) launch<DIR, 4, N>(fm, b, shape, u, dx, du, accumulate);  \
    else launch<DIR, 1, N>(fm, b, shape, u, dx, du, accumulate);       \
    return;
    PBX_FLUX_EXACT(5)
    PBX_FLUX_EXACT(9)
    PBX_FLUX_EXACT(11)
    PBX_FLUX_EXACT(13)
    PBX_FLUX_EXACT(15)
#undef PBX_FLUX_EXACT
    default:
      break;
  }
  if (nvar <= 32) {
    if (wide) launch<DIR, 4, 32>(fm, b, shape, u, dx, du, accumulate);
    else launch<DIR, 1, 32>(fm, b, shape, u, dx, du, accumulate);
  } else {
    // Many Maxwell branches: one lane keeps the window small.
    PBX_DEVICE_ASSERT(nvar <= max_flux_variables, "too many variables for the flux kernel");
    launch<DIR, 1, max_flux_variables>(fm, b, shape, u, dx, du, accumulate);
  }
}

template void add_flux_divergence<0>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);
template void add_flux_divergence<1>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);
template void add_flux_divergence<2>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool);

}  // namespace pbxshock
