// The ENO3 / local Lax-Friedrichs flux divergence as one "pencil" kernel per direction: each
// thread walks LANES neighbouring lines of cells along DIR together, with a six-cell window,
// so every cell's primitive state and physical flux are computed once and each face flux
// serves both of its cells from registers. The lane loops are innermost so the compiler
// vectorises them (in the y and z sweeps the lanes are neighbouring i, contiguous in memory).
// Measured against the scalar pencil and a three-kernel version in perf/RESULTS.md.
//
// CHARACTERISTIC reconstructs the five hydrodynamic variables in the characteristic fields of
// the face's averaged state (recon/characteristic.hpp); the rest stay component-wise. The two
// variants are instantiated in two translation units (split_flux_divergence.cpp,
// characteristic_flux_divergence.cpp) so a 2-core build compiles them side by side.
#pragma once
#include "core/patch_set.hpp"
#include "core/prefetch.hpp"
#include "core/variables.hpp"
#include "flux/llf_eno3_face.hpp"
#include "flux/material_flux.hpp"
#include "flux/positivity_limiter.hpp"
#include "flux/species_flux.hpp"
#include "flux/transported_variables.hpp"
#include "flux/split_flux_divergence.hpp"
#include "recon/characteristic.hpp"

namespace pbxshock {

namespace flux_pencil {

// The window sizes of layouts without an exact-count instantiation: the run-time count nv of
// transported variables is at most the window.
constexpr int generic_window = 32;
constexpr bool is_exact_count(int nvmax) { return nvmax != generic_window && nvmax != max_flux_variables; }

// Lanes run along i for the y and z sweeps, along j for the x sweep.
constexpr int lane_dir(int dir) { return dir == 0 ? 1 : 0; }

// The box of line starts: interior in the transverse directions (one start per LANES lines
// along the lane direction), one entry along DIR.
inline IndexBox pencil_starts(int np, const PatchShape& s, int dir, int lanes) {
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

// NVMAX sizes the register window. Unless it is a generic window it is the material's exact
// count of transported variables (transported_variables.hpp: 5 fluid, 8 solid, 12 reacting
// solid in 2D), so the variable loops unroll: 1.4x faster than a runtime count on the HMX step
// (perf/RESULTS.md). Generic windows hold a runtime count nv <= NVMAX.
template <int DIR, int LANES, int NVMAX, EosFamily F, bool CHARACTERISTIC>
void launch(const FluxModel& mat, Real bias, Real limiter_dt, const PatchShape& shape, const Pack5& u,
            const RealView2& dx, const Pack5& du, bool accumulate, const PatchSet& patches, const Pack5& faces) {
  constexpr int nvmax = NVMAX;
  const TransportedVariables tv = transported_variables(mat.vars);
  const int ntransported = tv.count;
  // The species come last in the window (transported_variables.hpp); -1 without chemistry.
  const int species_first = mat.vars.has_species() ? tv.count - tarver_species : -1;
  constexpr int width = 6;  // cells n-3..n+2 feed the face n-1/2
  constexpr int LD = lane_dir(DIR);
  // Cells ahead to prefetch: along x a line holds 8 cells, so 8; across rows, 4 rows.
  constexpr int prefetch_distance = DIR == 0 ? 8 : 4;
  const int np = int(u.extent(0));
  const int first = shape.begin(DIR), last = shape.end(DIR);  // interior cells [first, last)
  const int lane0 = shape.begin(LD);
  // The patch's two boundary faces along DIR, stored for flux correction when asked for
  // (split_flux_divergence.hpp): (patch, low/high, transported variable, a, b), with a and b
  // the interior indices across DIR (j, k for x; i, k for y; i, j for z).
  const bool store_faces = faces.data() != nullptr;
  const int across_a = DIR == 0 ? shape.begin(1) : shape.begin(0);
  const int across_b = DIR == 2 ? shape.begin(1) : shape.begin(2);

  par_for("flux_divergence", restrict_to(pencil_starts(np, shape, DIR, LANES), patches), KOKKOS_LAMBDA(int p, int ks, int js, int is) {
    // Index of cell n along DIR in lane l.
    auto cell = [&](int n, int l, int& k, int& j, int& i) {
      k = ks; j = js; i = is;
      if constexpr (LD == 0) i = lane0 + (is - lane0) * LANES + l;
      else j = lane0 + (js - lane0) * LANES + l;
      if constexpr (DIR == 0) i = n;
      else if constexpr (DIR == 1) j = n;
      else k = n;
    };
    const int nv = is_exact_count(NVMAX) ? NVMAX : ntransported;
    // The window: per slot a cell's q and f, and their differences from the previous cell
    // along the line (dq, df: what the face reconstruction needs), and its signal speed.
    Real q[width][nvmax][LANES], f[width][nvmax][LANES], dq[width][nvmax][LANES], df[width][nvmax][LANES];
    Real speed[width][LANES];
    Real bulk_c2[width][LANES];  // for the positivity limiter's floors
    // A cell's primitive state, physical flux and signal speed into window slot `slot`, in
    // separate lane loops so the costly one (the EOS: a division and a cube root per cell)
    // vectorises: the branch-stress sum has run-time trip counts and stays out of it.
    auto load = [&](int slot, int n, int previous_slot) {
      // Lanes are contiguous in memory in the y and z sweeps; by pointer arithmetic the
      // compiler sees that (index arithmetic per lane compiled to extract-and-insert gathers).
      Real qc[nvmax][LANES];
      {
        int k, j, i;
        cell(n, 0, k, j, i);
        const Real* lane0_cell = &u(p, 0, k, j, i);
        const long var_stride = long(u.stride(1));
        const long lane_stride = LD == 0 ? 1 : long(u.stride(3));
        for (int v = 0; v < nv; ++v)
          for (int l = 0; l < LANES; ++l) qc[v][l] = lane0_cell[tv.var[v] * var_stride + l * lane_stride];
        // Ask for the cell prefetch_distance ahead along the line, every lane's line of every
        // variable, and for its du (read back by the accumulating sweeps).
        const int ahead = n + prefetch_distance < last + 2 ? n + prefetch_distance : last + 2;
        int ka, ja, ia;
        cell(ahead, 0, ka, ja, ia);
        const Real* next_cell = &u(p, 0, ka, ja, ia);
        const Real* next_du = &du(p, 0, ka, ja, ia);
        const long du_var_stride = long(du.stride(1)), du_lane_stride = LD == 0 ? 1 : long(du.stride(3));
        for (int v = 0; v < nv; ++v)
          for (int l = 0; l < LANES; l += (LD == 0 && LANES > 1 ? LANES - 1 : 1)) {
            prefetch_for_read(next_cell + tv.var[v] * var_stride + l * lane_stride);
            if (accumulate) prefetch_for_read(next_du + tv.var[v] * du_var_stride + l * du_lane_stride);
          }
      }
      Real fluid[5][LANES];  // u_x, u_y, u_z, p, c^2
      for (int l = 0; l < LANES; ++l) {
        const Real ql[cons::count] = {qc[0][l], qc[1][l], qc[2][l], qc[3][l], qc[4][l]};
        const Primitive w = fluid_primitive<F>(mat, ql);
        for (int d = 0; d < 3; ++d) fluid[d][l] = w.u[d];
        fluid[3][l] = w.p;
        fluid[4][l] = w.c2;
        bulk_c2[slot][l] = w.c2;
      }
      // add_branch_stresses, lane-wise: summed per lane in a scalar Primitive, the sums were
      // read back as vectors and stalled on store forwarding (16 % of the load).
      Real S[6][LANES] = {};
      if constexpr (NVMAX > cons::count) {
        const VarLayout& vl = mat.vars;
        Real inv_rho[LANES];
        for (int l = 0; l < LANES; ++l) inv_rho[l] = 1.0 / qc[cons::density][l];
        const int nc = tv.stress_per_branch;
        for (int b = 0; b < vl.n_branches; ++b)
          for (int c = 0; c < nc; ++c)
            for (int l = 0; l < LANES; ++l) S[tv.component[c]][l] += qc[cons::count + b * nc + c][l] * inv_rho[l];
        if (vl.n_branches > 0)
          for (int l = 0; l < LANES; ++l) fluid[4][l] += 4.0 / 3.0 * mat.shear_modulus * inv_rho[l];
      }
      for (int l = 0; l < LANES; ++l) {
        Primitive w;
        w.rho = qc[cons::density][l];
        for (int d = 0; d < 3; ++d) w.u[d] = fluid[d][l];
        w.p = fluid[3][l];
        w.c2 = fluid[4][l];
        for (int c = 0; c < 6; ++c) w.S[c] = S[c][l];
        Real ql[nvmax], fc[nvmax];
        for (int v = 0; v < nv; ++v) ql[v] = qc[v][l];
        material_flux<DIR>(w, ql, nv, fc);
        for (int v = 0; v < nv; ++v) {
          q[slot][v][l] = ql[v];
          f[slot][v][l] = fc[v];
        }
        speed[slot][l] = signal_speed<DIR>(w);
      }
      if (previous_slot >= 0)
        for (int v = 0; v < nv; ++v)
          for (int l = 0; l < LANES; ++l) {
            dq[slot][v][l] = q[slot][v][l] - q[previous_slot][v][l];
            df[slot][v][l] = f[slot][v][l] - f[previous_slot][v][l];
          }
    };
    for (int s = 0; s < width; ++s) load(s, first - 3 + s, s - 1);
    const Real inv_dx = 1.0 / dx(p, DIR);
    Real left_face[nvmax][LANES];
    // Face fluxes of variable v, one per lane, into boundary face `side` (0 low, 1 high).
    auto store_face = [&](int side, int v, const Real* lane_faces) {
      for (int l = 0; l < LANES; ++l) {
        int k, j, i;
        cell(first, l, k, j, i);
        const int a = (DIR == 0 ? j : i) - across_a, b = (DIR == 2 ? j : k) - across_b;
        faces(p, side, v, a, b) = lane_faces[l];
      }
    };
    int base = 0;  // the window is a ring: cell n - 3 + s sits in slot (base + s) mod width
    for (int n = first; n <= last; ++n) {  // face n - 1/2
      int slot[width];
      for (int s = 0; s < width; ++s) slot[s] = base + s < width ? base + s : base + s - width;
      Real alpha[LANES];
      for (int l = 0; l < LANES; ++l) {
        alpha[l] = 0;
        for (int s = 0; s < width; ++s) alpha[l] = speed[slot[s]][l] > alpha[l] ? speed[slot[s]][l] : alpha[l];
      }
      Real face[nvmax][LANES];
      constexpr int first_componentwise = CHARACTERISTIC ? hydro_fields : 0;
      // The species' faces are not reconstructed: they follow the mass flux below, and the
      // positivity limiter's factor reads the hydro variables only (their LLF-ENO3 faces cost
      // a third of a reacting solid's face loop and were overwritten).
      // A fluid's window (5 variables) has none: its loop bound stays the exact count.
      int reconstructed_end = nv;
      if constexpr (NVMAX > cons::count)
        if (species_first >= 0) {
          reconstructed_end = species_first;
          for (int v = species_first; v < nv; ++v)
            for (int l = 0; l < LANES; ++l) face[v][l] = 0;
        }
      for (int v = first_componentwise; v < reconstructed_end; ++v)
        for (int l = 0; l < LANES; ++l) {
          Real dqs[width], dfs[width];
          for (int s = 1; s < width; ++s) {
            dqs[s] = dq[slot[s]][v][l];
            dfs[s] = df[slot[s]][v][l];
          }
          face[v][l] = llf_eno3_face(q[slot[2]][v][l], f[slot[2]][v][l], q[slot[3]][v][l], f[slot[3]][v][l], dqs, dfs,
                                     alpha[l], bias);
        }
      if constexpr (CHARACTERISTIC) {
        // Every loop below has the lanes innermost, so it vectorises like the component-wise
        // path (a per-lane loop over the projections ran 4.5x slower than component-wise).
        // Eigenvectors at the mean of cells n-1 and n (the face's two centre cells).
        Real L[hydro_fields][hydro_fields][LANES], R[hydro_fields][hydro_fields][LANES];
        for (int l = 0; l < LANES; ++l) {
          Real mean[hydro_fields];
          for (int v = 0; v < hydro_fields; ++v) mean[v] = 0.5 * (q[slot[2]][v][l] + q[slot[3]][v][l]);
          // The primitive state with the EOS form evaluated once: it gives p, c^2 and Gamma = b/rho
          // (fluid_primitive would evaluate it a second time for Gamma).
          const Real rho = mean[cons::density], inv_rho = 1.0 / rho;
          const Real vel[3] = {mean[cons::mom_x] * inv_rho, mean[cons::mom_y] * inv_rho, mean[cons::mom_z] * inv_rho};
          // The same arithmetic as fluid_primitive.
          const Real kinetic = 0.5 * rho * (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
          const Real e = (mean[cons::energy] - kinetic) * inv_rho;
          const EosForm form = eos_form<F>(mat.eos, rho);
          const Real pressure = form.curve.a + form.curve.b * e;
          HydroEigenvectors ev;
          hydro_eigenvectors<DIR>(vel, (mean[cons::energy] + pressure) / rho, eos_sound_speed_sq(form, rho, e, pressure),
                                  form.curve.b / rho, ev);
          for (int a = 0; a < hydro_fields; ++a)
            for (int b = 0; b < hydro_fields; ++b) {
              L[a][b][l] = ev.L[a][b];
              R[a][b][l] = ev.R[a][b];
            }
        }
        // One alpha for every field, the component-wise scheme's. Each field's own, max |lambda_k|
        // over the stencil (Shu, NASA/CR-97-206253 §4.2), was tried: it sharpened the 1D tubes
        // (Sod L1 -6 %, water -30 %) but left stronger stripes behind the slow shocks of the 2D
        // Riemann configuration 3 (TV +24 % against component-wise, where one alpha gives
        // -33 %; docs/verification.md).
        Real field_face[hydro_fields][LANES];
        for (int k = 0; k < hydro_fields; ++k) {
          // Project the window's differences (not differences of projected values: the
          // energy's size would cost digits) and the two centre cells.
          Real dqs[width][LANES], dfs[width][LANES], centre[4][LANES];
          for (int s = 1; s < width; ++s)
            for (int l = 0; l < LANES; ++l) {
              Real a = 0, b = 0;
              for (int v = 0; v < hydro_fields; ++v) {
                a += L[k][v][l] * dq[slot[s]][v][l];
                b += L[k][v][l] * df[slot[s]][v][l];
              }
              dqs[s][l] = a;
              dfs[s][l] = b;
            }
          for (int l = 0; l < LANES; ++l) {
            Real q2 = 0, f2 = 0, q3 = 0, f3 = 0;
            for (int v = 0; v < hydro_fields; ++v) {
              q2 += L[k][v][l] * q[slot[2]][v][l];
              f2 += L[k][v][l] * f[slot[2]][v][l];
              q3 += L[k][v][l] * q[slot[3]][v][l];
              f3 += L[k][v][l] * f[slot[3]][v][l];
            }
            centre[0][l] = q2; centre[1][l] = f2; centre[2][l] = q3; centre[3][l] = f3;
          }
          for (int l = 0; l < LANES; ++l) {
            Real dql[width], dfl[width];
            for (int s = 1; s < width; ++s) {
              dql[s] = dqs[s][l];
              dfl[s] = dfs[s][l];
            }
            field_face[k][l] =
                llf_eno3_face(centre[0][l], centre[1][l], centre[2][l], centre[3][l], dql, dfl, alpha[l], bias);
          }
        }
        for (int v = 0; v < hydro_fields; ++v)
          for (int l = 0; l < LANES; ++l) {
            Real sum = 0;
            for (int k = 0; k < hydro_fields; ++k) sum += R[v][k][l] * field_face[k][l];
            face[v][l] = sum;
          }
      }
      if (limiter_dt > 0) {
        // Positivity (positivity_limiter.hpp): test the half states of cells n-1 and n with the
        // high-order flux, lane-wise so the EOS vectorises; limit only the lanes that fail.
        const Real c = 2 * limiter_dt * inv_dx;
        const int a = slot[2], b = slot[3];
        // Branch-free (bitwise &, no early exit): with && and an `any` accumulated in this
        // loop it did not vectorise ("control flow in loop") and cost a quarter of the step.
        int fails[LANES];
        for (int l = 0; l < LANES; ++l) {
          Real fc[cons::count], qa[cons::count], fa[cons::count], qb[cons::count], fb[cons::count];
          for (int v = 0; v < cons::count; ++v) {
            fc[v] = face[v][l];
            qa[v] = q[a][v][l]; fa[v] = f[a][v][l];
            qb[v] = q[b][v][l]; fb[v] = f[b][v][l];
          }
          Real ua[cons::count], ub[cons::count], rho_a, c2_a, rho_b, c2_b;
          half_state(qa, fa, fc, -c, ua);
          half_state(qb, fb, fc, c, ub);
          density_and_c2<F>(mat, ua, rho_a, c2_a);
          density_and_c2<F>(mat, ub, rho_b, c2_b);
          const int ok = int(rho_a >= positivity_margin * qa[cons::density]) & int(c2_a >= positivity_margin * bulk_c2[a][l]) &
                         int(rho_b >= positivity_margin * qb[cons::density]) & int(c2_b >= positivity_margin * bulk_c2[b][l]);
          fails[l] = 1 - ok;
        }
        int any_fails = 0;
        for (int l = 0; l < LANES; ++l) any_fails |= fails[l];
        if (any_fails)
          for (int l = 0; l < LANES; ++l) {
            if (!fails[l]) continue;
            Real qa[nvmax], fa[nvmax], qb[nvmax], fb[nvmax], fc[nvmax];
            for (int v = 0; v < nv; ++v) {
              qa[v] = q[a][v][l]; fa[v] = f[a][v][l];
              qb[v] = q[b][v][l]; fb[v] = f[b][v][l];
              fc[v] = face[v][l];
            }
            limit_face_flux<F>(mat, nv, qa, fa, bulk_c2[a][l], qb, fb, bulk_c2[b][l], alpha[l], c, fc);
            for (int v = 0; v < nv; ++v) face[v][l] = fc[v];
          }
      }
      // After the positivity limiter, which may have changed the mass flux: the species
      // fluxes follow the mass flux that is applied (species_flux.hpp). A fluid's window (5
      // variables) has no room for species.
      if constexpr (NVMAX > cons::count)
        for (int l = 0; l < LANES && species_first >= 0; ++l) {
          const Real mass = face[cons::density][l];
          Real y[tarver_species], sum = 0;
          for (int s = 0; s < tarver_species; ++s) {
            const int v = species_first + s;
            Real cell_y[4];  // cells n-2 .. n+1: window slots 1 .. 4
            for (int c = 0; c < 4; ++c) cell_y[c] = q[slot[c + 1]][v][l] / q[slot[c + 1]][cons::density][l];
            y[s] = upwind_face_fraction(cell_y[0], cell_y[1], cell_y[2], cell_y[3], mass >= 0);
            sum += y[s];
          }
          const Real scale = sum > 0 ? mass / sum : Real(0);
          for (int s = 0; s < tarver_species; ++s) face[species_first + s][l] = y[s] * scale;
        }
      for (int v = 0; v < nv; ++v) {
        if (n > first) {
          // Pointer arithmetic as in the loads: per-lane index arithmetic cost a fifth of
          // the x sweep's face loop.
          int k, j, i;
          cell(n - 1, 0, k, j, i);
          Real* const out = &du(p, tv.var[v], k, j, i);
          const long lane_stride = LD == 0 ? 1 : long(du.stride(3));
          for (int l = 0; l < LANES; ++l) {
            const Real d = -(face[v][l] - left_face[v][l]) * inv_dx;
            out[l * lane_stride] = accumulate ? out[l * lane_stride] + d : d;
          }
        } else if (store_faces) {
          // The low boundary face, in the branch the first face takes anyway: a test of its
          // own in this loop cost the y sweep 45 % even with no faces to store.
          store_face(0, v, face[v]);
        }
        for (int l = 0; l < LANES; ++l) left_face[v][l] = face[v][l];
      }
      if (tv.skips_zz && !accumulate && n > first) {
        // The zz components are not transported: their rate starts from zero (the stress
        // rate adds its source; the stage's constraint then overwrites them).
        int k, j, i;
        cell(n - 1, 0, k, j, i);
        const long lane_stride = LD == 0 ? 1 : long(du.stride(3));
        for (int b = 0; b < mat.vars.n_branches; ++b) {
          Real* const out = &du(p, mat.vars.stress(b, stress_zz), k, j, i);
          for (int l = 0; l < LANES; ++l) out[l * lane_stride] = 0;
        }
      }
      if (n == last) break;
      // Advance the window one cell: cell n + 3 replaces cell n - 3 in its slot (a ring, not
      // a slide: copying the window cost a fifth of the face loop on the 13-variable step).
      load(base, n + 3, base == 0 ? width - 1 : base - 1);
      base = base + 1 < width ? base + 1 : 0;
    }
    // The high boundary face: the last face of the loop, kept as left_face.
    if (store_faces)
      for (int v = 0; v < nv; ++v) store_face(1, v, left_face[v]);
  });
}

template <int DIR, int NV, EosFamily F, bool C>
void launch_lanes(bool wide, const FluxModel& fm, Real b, Real lim, const PatchShape& shape, const Pack5& u,
                  const RealView2& dx, const Pack5& du, bool accumulate, const PatchSet& patches, const Pack5& faces) {
  if (wide) launch<DIR, 4, NV, F, C>(fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
  else launch<DIR, 1, NV, F, C>(fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
}

// The EOS fixed at compile time for the layouts in use (so the cell loads vectorise): a fluid
// of any kind (5 variables), and Birch-Murnaghan or Us-Up solids in 2D (9, 13). A gas given
// strength takes the run-time switch.
template <int DIR, int NV, bool C>
void launch_family(EosFamily family, bool wide, const FluxModel& fm, Real b, Real lim, const PatchShape& shape,
                   const Pack5& u, const RealView2& dx, const Pack5& du, bool accumulate, const PatchSet& patches, const Pack5& faces) {
  switch (family) {
    case EosFamily::gas:
      if constexpr (NV == cons::count) return launch_lanes<DIR, NV, EosFamily::gas, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
      break;
    case EosFamily::birch_murnaghan:
      return launch_lanes<DIR, NV, EosFamily::birch_murnaghan, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case EosFamily::us_up:
      return launch_lanes<DIR, NV, EosFamily::us_up, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case EosFamily::any:
      break;
  }
  launch_lanes<DIR, NV, EosFamily::any, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
}

// The launcher of one variant: picks the lane width, the exact variable count and the EOS
// family.
template <int DIR, bool C>
void flux_divergence_variant(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape,
                             const Pack5& u, const RealView2& dx, const Pack5& du, bool accumulate, Real stage_dt,
                             const PatchSet& patches, const Pack5& faces) {
  // Lanes must tile the patch's extent along the lane direction; a GPU build uses one lane
  // per thread (its parallelism comes from the threads, and registers are scarce).
  const int extent = shape.n[lane_dir(DIR)];
#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP)
  const bool wide = false;
#else
  const bool wide = extent % 4 == 0;
#endif
  const Real b = scheme.eno3_bias;
  // The forward-Euler update is split equally among the directions in use (D lambda per
  // direction, positivity_limiter.hpp); 0 switches the limiter off.
  const Real lim = scheme.positivity_limiter ? stage_dt * shape.dim : 0;
  const FluxModel fm = flux_model(mat);
  const EosFamily family = eos_family(mat.eos.kind);
  // Exact counts of the transported layouts in use: fluid 5; one branch 8 (2D) / 11 (3D); with
  // species 12 / 15; Estane in 2D lumped for a 15 ns run (the corner deck), 26: an elastic
  // branch and 6 relaxing ones (Us-Up).
  const int nt = transported_variables(mat.vars).count;
  switch (nt) {
    case 5: return launch_family<DIR, 5, C>(family, wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case 8: return launch_family<DIR, 8, C>(family, wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case 12: return launch_family<DIR, 12, C>(family, wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case 11: return launch_lanes<DIR, 11, EosFamily::any, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case 15: return launch_lanes<DIR, 15, EosFamily::any, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
    case 26:
      if constexpr (!C)
        if (family == EosFamily::us_up)
          return launch_lanes<DIR, 26, EosFamily::us_up, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
      break;
    default: break;
  }
  if (nt <= generic_window)
    return launch_lanes<DIR, generic_window, EosFamily::any, C>(wide, fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
  // Many Maxwell branches: one lane keeps the window small.
  PBX_DEVICE_ASSERT(nt <= max_flux_variables, "too many variables for the flux kernel");
  launch<DIR, 1, max_flux_variables, EosFamily::any, C>(fm, b, lim, shape, u, dx, du, accumulate, patches, faces);
}

}  // namespace flux_pencil
}  // namespace pbxshock
