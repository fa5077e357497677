// The two operators between a coarse cell and its 2^dim children, for the coarse-fine ghost
// cells of a refined mesh (docs/refinement.md):
// - restriction: a coarse value is the mean of its children (their volumes are equal, so this
//   is the volume-weighted average, and it conserves mass, momentum and energy); bit flags
//   are ORed instead;
// - prolongation: a child's value is the coarse value plus the slope along each axis times
//   the child's offset (+-1/4 of a coarse cell), plus, unlimited, the cross term of each
//   plane of two axes times the product of the offsets (+-1/16). Its children average back to
//   the coarse value exactly in exact arithmetic, so prolongation is conservative by
//   construction. Central (slopes the mean of the one-sided differences, cross terms from the
//   diagonal neighbours) is exact for quadratic fields; levelsets, which must stay smooth,
//   use it. Limited (states) scales the central children's departures from the coarse value
//   by the largest factor in [0, 1] that keeps every child within the range of the coarse
//   cell and its face neighbours (Barth & Jespersen): no new extrema, and the central
//   accuracy wherever the field is monotone. The minmod slopes used before (no cross terms)
//   left each child second-order accurate, with an error alternating in sign from child to
//   child, and the isentropic vortex crossing into a finer region converged at order 1.2
//   (docs/refinement.md).
// - smooth ranges (the ghost cells only): with smooth_range > 0, a variable whose values over
//   the whole stencil (face and diagonal neighbours) span at most smooth_range times their
//   largest magnitude keeps its central children, unlimited. The bound above flattens the
//   children near every smooth extremum, which cost the isentropic vortex crossing into a
//   finer region its second order (orders 2.71, 1.86 from base 32 to 128); a smooth field's
//   variation per cell falls below the threshold as the mesh is refined. The test is one of
//   size, not of smoothness: a jump above the range is limited at every resolution, one
//   below it (a weak shock) never is. The central children leave the stencil's span W by at
//   most 9/32 W in 2D (W/8 per slope, W/32 for the cross term) and 15/32 W in 3D, so a
//   positive variable stays positive for any smooth_range below 32/47 = 0.68 (the deck
//   allows up to 0.5). A regrid's children (real cells) keep the strict bound.
// - a state with species (prolong_children): the density and every partial density rho Y_i
//   share one factor, the smallest of theirs. The central departures are linear in the
//   coarse values, so the children's rho Y_i then sum to the child's rho whenever the coarse
//   cells' do; a factor of each variable's own let the mass fractions of a child drift from
//   summing to 1 (0.99975 to 1.00042 on the refined corner deck, perf/RESULTS.md).
// Both read their inputs through an accessor `at(ox, oy, oz)`, the value of the coarse (or
// fine) cell at that offset, so the same code serves any view layout, on host and device.
// Prolongation asks for the cell, its face neighbours and its diagonal neighbours in each
// plane of two axes (offsets with two nonzero components), never for more.
#pragma once
#include "core/math.hpp"
#include "core/types.hpp"
#include "core/var_layout.hpp"

namespace pbxshock {

// bit_flags: a pack of bits stored as reals (the ghost-fluid bond state): a child copies its
// parent, and a restriction ORs the children's bits (restricted_bits below: a regrid's and the
// coarse-fine ghosts' of exchange_bit_flags), which a mean would turn into fractions.
enum class ProlongationSlope { limited, central, bit_flags };

// What prolongation reads of one variable around a coarse cell: the cell, the sums of its
// one-sided differences along each axis, the cross term of each plane of two axes, and the
// range of the cell and its face neighbours. DIM a template parameter, so that the loops over
// axes, planes and children unroll (a runtime dim made the ghost prolongation pass 1.6 times
// dearer): the functions below dispatch.
template <int DIM>
struct ProlongationStencil {
  Real centre, slope_sum[3] = {0, 0, 0}, cross[3] = {0, 0, 0};
  Real lo, hi;               // the cell and its face neighbours: the bound
  Real wide_lo, wide_hi;     // the whole stencil, diagonal neighbours too: the smooth-range test

  ProlongationStencil() = default;  // for arrays of them (prolong_children_in)
  template <class CoarseAt>
  KOKKOS_INLINE_FUNCTION explicit ProlongationStencil(const CoarseAt& at) : centre(at(0, 0, 0)), lo(centre), hi(centre) {
    for (int d = 0; d < DIM; ++d) {
      const int e[3] = {d == 0, d == 1, d == 2};
      const Real down = at(-e[0], -e[1], -e[2]), up = at(e[0], e[1], e[2]);
      slope_sum[d] = (centre - down) + (up - centre);  // as the one-sided differences' sum
      lo = down < lo ? down : lo;
      lo = up < lo ? up : lo;
      hi = down > hi ? down : hi;
      hi = up > hi ? up : hi;
    }
    wide_lo = lo;
    wide_hi = hi;
    // Cross term of the plane of axes d1 < d2 (index d1 + d2 - 1): the mixed central
    // difference (u(+,+) - u(+,-) - u(-,+) + u(-,-)) / 4.
    for (int d1 = 0; d1 < DIM; ++d1)
      for (int d2 = d1 + 1; d2 < DIM; ++d2) {
        int pp[3] = {0, 0, 0}, pm[3] = {0, 0, 0};
        pp[d1] = pp[d2] = pm[d1] = 1;
        pm[d2] = -1;
        const Real corner[4] = {at(pp[0], pp[1], pp[2]), at(pm[0], pm[1], pm[2]), at(-pm[0], -pm[1], -pm[2]),
                                at(-pp[0], -pp[1], -pp[2])};
        cross[d1 + d2 - 1] = Real(0.25) * (corner[0] - corner[1] - corner[2] + corner[3]);
        for (int c = 0; c < 4; ++c) {
          wide_lo = corner[c] < wide_lo ? corner[c] : wide_lo;
          wide_hi = corner[c] > wide_hi ? corner[c] : wide_hi;
        }
      }
  }

  // The central child (bx, by, bz) (each 0 or 1).
  KOKKOS_INLINE_FUNCTION Real central_child(int bx, int by, int bz) const {
    const int b[3] = {bx, by, bz};
    Real value = centre;
    for (int d = 0; d < DIM; ++d) value += (b[d] ? Real(0.125) : Real(-0.125)) * slope_sum[d];
    for (int d1 = 0; d1 < DIM; ++d1)
      for (int d2 = d1 + 1; d2 < DIM; ++d2) value += (b[d1] == b[d2] ? Real(0.0625) : Real(-0.0625)) * cross[d1 + d2 - 1];
    return value;
  }

  // The largest factor in [0, 1] of the central children's departures from the cell that
  // keeps every child within [lo, hi] (Barth & Jespersen, AIAA 89-0366): the same for every
  // child, so they still average back to the cell. 1 where the stencil spans at most
  // smooth_range of its largest magnitude (see the file comment; 0: never).
  KOKKOS_INLINE_FUNCTION Real limiter_factor(Real smooth_range = 0) const {
    const Real magnitude = wide_hi > -wide_lo ? wide_hi : -wide_lo;
    if (wide_hi - wide_lo <= smooth_range * magnitude && smooth_range > 0) return 1;
    // Only the children with the largest and the smallest departure can set the factor: for
    // hi - centre >= 0 a rounded quotient (hi - centre) / d does not grow with d, and
    // centre + d > hi holds for the largest d if for any. So two divisions, not one per child,
    // give the same factor bit for bit (9 % of the ghost prolongation's time on the refined
    // corner deck, measured before it built one stencil per parent).
    Real up = 0, down = 0;  // the largest positive and the most negative departure
    for (int c = 0; c < (1 << DIM); ++c) {
      const Real departure = central_child(c & 1, (c >> 1) & 1, (c >> 2) & 1) - centre;
      // Plain comparisons, not math::fmin/fmax: their NaN handling made the pass 1.7 times dearer.
      up = departure > up ? departure : up;
      down = departure < down ? departure : down;
    }
    Real theta = 1;
    if (up > 0 && centre + up > hi) {
      const Real bound = (hi - centre) / up;
      theta = bound < theta ? bound : theta;
    }
    if (down < 0 && centre + down < lo) {
      const Real bound = (lo - centre) / down;
      theta = bound < theta ? bound : theta;
    }
    return theta;
  }

  KOKKOS_INLINE_FUNCTION Real limited_child(int bx, int by, int bz, Real theta) const {
    return centre + theta * (central_child(bx, by, bz) - centre);
  }
};

// Every variable of `count` children of one coarse cell, in a pack with nv variables:
// at(v, ox, oy, oz) reads variable v of the coarse cell at that offset, child_bits(r) gives
// child r's position (bit d set for the upper half along d), store(r, v, value) writes it.
// Each variable's stencil and limiter factor depend on the coarse cell alone, so they are
// built once for all its children (the ghost prolongation, which lists a parent's ghost
// children together, was bound by rebuilding them per child). With species0 > 0 (the species
// follow the hydro variables; -1 without) and the limited slope, the density (variable 0) and
// the partial densities (variables species0 to nv - 1) share the smallest of their limiter
// factors (see the file comment); every other variable takes its own factor (limited), its
// central children (central) or its parent's value (bit flags).
template <int DIM, class VarAt, class ChildBits, class Store>
KOKKOS_INLINE_FUNCTION void prolong_children_in(const VarAt& at, int nv, int species0, int count,
                                                const ChildBits& child_bits, ProlongationSlope slope, const Store& store,
                                                Real smooth_range) {
  // Every layout with species holds Tarver's four (core/var_layout.hpp): the tied variables'
  // stencils, built once for the factor, are kept for their children.
  const bool tied = species0 > 0 && nv - species0 <= tarver_species && slope == ProlongationSlope::limited;
  ProlongationStencil<DIM> kept[1 + tarver_species];  // rho, then the species in order
  Real tied_theta = 1;
  if (tied)
    for (int t = 0; t < 1 + nv - species0; ++t) {
      const int v = t == 0 ? 0 : species0 + t - 1;
      kept[t] = ProlongationStencil<DIM>([&](int ox, int oy, int oz) { return at(v, ox, oy, oz); });
      const Real theta = kept[t].limiter_factor(smooth_range);
      tied_theta = theta < tied_theta ? theta : tied_theta;
    }
  for (int v = 0; v < nv; ++v) {
    if (slope == ProlongationSlope::bit_flags) {
      const Real parent = at(v, 0, 0, 0);
      for (int r = 0; r < count; ++r) store(r, v, parent);
      continue;
    }
    // central: the stencil's central children; otherwise limited by theta.
    auto store_children = [&](const ProlongationStencil<DIM>& st, bool central, Real theta) {
      for (int r = 0; r < count; ++r) {
        const int b = child_bits(r);
        store(r, v, central ? st.central_child(b & 1, (b >> 1) & 1, (b >> 2) & 1)
                            : st.limited_child(b & 1, (b >> 1) & 1, (b >> 2) & 1, theta));
      }
    };
    if (tied && (v == 0 || v >= species0)) {
      store_children(kept[v == 0 ? 0 : 1 + v - species0], false, tied_theta);
    } else {
      const ProlongationStencil<DIM> st([&](int ox, int oy, int oz) { return at(v, ox, oy, oz); });
      if (slope == ProlongationSlope::central) store_children(st, true, 1);
      else store_children(st, false, st.limiter_factor(smooth_range));
    }
  }
}

template <class VarAt, class ChildBits, class Store>
KOKKOS_INLINE_FUNCTION void prolong_children(const VarAt& at, int dim, int nv, int species0, int count,
                                             const ChildBits& child_bits, ProlongationSlope slope, const Store& store,
                                             Real smooth_range = 0) {
  if (dim == 1) prolong_children_in<1>(at, nv, species0, count, child_bits, slope, store, smooth_range);
  else if (dim == 2) prolong_children_in<2>(at, nv, species0, count, child_bits, slope, store, smooth_range);
  else prolong_children_in<3>(at, nv, species0, count, child_bits, slope, store, smooth_range);
}

// One child (cx, cy, cz) (each 0 or 1) of prolong_children: store(v, value).
template <class VarAt, class Store>
KOKKOS_INLINE_FUNCTION void prolong_state(const VarAt& at, int dim, int nv, int species0, int cx, int cy, int cz,
                                          ProlongationSlope slope, const Store& store, Real smooth_range = 0) {
  const int bits = cx | (cy << 1) | (cz << 2);
  prolong_children(at, dim, nv, species0, 1, [&](int) { return bits; }, slope,
                   [&](int, int v, Real value) { store(v, value); }, smooth_range);
}

// The value of child (cx, cy, cz) (each 0 or 1; 0 on axes beyond dim) of the coarse cell
// at(0, 0, 0), from that cell, its face neighbours at(+-1, 0, 0), ... and, for the cross
// terms, its diagonal neighbours at(+-1, +-1, 0), ...: prolong_children for one variable and
// one child, so the operator tests exercise the ghost fill's and the regrid's code.
// smooth_range: see the file comment (limited slopes only; 0: the strict bound everywhere).
template <class CoarseAt>
KOKKOS_INLINE_FUNCTION Real prolonged_value(const CoarseAt& at, int dim, int cx, int cy, int cz,
                                            ProlongationSlope slope, Real smooth_range = 0) {
  Real value = 0;
  prolong_state([&](int, int ox, int oy, int oz) { return at(ox, oy, oz); }, dim, 1, -1, cx, cy, cz, slope,
                [&](int, Real v) { value = v; }, smooth_range);
  return value;
}

// Calls visit(i, j, k) for the 2^dim children of a coarse cell, i, j, k in {0, 1} (0 beyond
// dim), k slowest; returns their count.
template <class Visit>
KOKKOS_INLINE_FUNCTION int for_each_child(int dim, const Visit& visit) {
  const int nk = dim >= 3 ? 2 : 1, nj = dim >= 2 ? 2 : 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < 2; ++i) visit(i, j, k);
  return 2 * nj * nk;
}

// The mean of the 2^dim fine cells at(i, j, k).
template <class FineAt>
KOKKOS_INLINE_FUNCTION Real restricted_value(const FineAt& at, int dim) {
  Real sum = 0;
  const int n = for_each_child(dim, [&](int i, int j, int k) { sum += at(i, j, k); });
  return sum / Real(n);
}

// The bitwise OR of the 2^dim fine cells' bits at(i, j, k) (a pack of bit flags, such as the
// ghost-fluid bond state: a coarse cell is unbonded for a pair where any of its children is;
// a mean would give fractions of bits).
template <class FineAt>
KOKKOS_INLINE_FUNCTION Real restricted_bits(const FineAt& at, int dim) {
  long bits = 0;
  for_each_child(dim, [&](int i, int j, int k) { bits |= long(at(i, j, k)); });
  return Real(bits);
}

}  // namespace pbxshock
