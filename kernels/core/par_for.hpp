// The one launch wrapper every kernel goes through (AthenaK's par_for idea): a 4D index space
// (patch, k, j, i) launched as one tiled MDRangePolicy, one code path for 1D, 2D and 3D. A box
// may name a list of patches instead of all of them (a material updated only where its
// levelset band is: core/patch_set.hpp); the functor still receives the patch's own index.
#pragma once
#include <string>
#include "core/types.hpp"

namespace pbxshock {

struct IndexBox {
  int np = 0;           // number of patches: 0 .. np-1, or the first np entries of `patches`
  int k0 = 0, k1 = 0;   // [k0, k1)
  int j0 = 0, j1 = 0;
  int i0 = 0, i1 = 0;
  IntView1 patches;     // empty: every patch; else the patch of launch index q is patches(q)
};

// Tiles of one full row of i by up to 4 rows of j: measured fastest on OpenMP (perf/RESULTS.md,
// "launch pattern"), ~4x faster than a flattened RangePolicy whose index decode costs three
// 64-bit divisions per cell. On a GPU the same tile is a 4 x ni thread block.
template <class Schedule = Kokkos::Schedule<Kokkos::Static>>
inline Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<4>, Schedule> box_policy(const IndexBox& b) {
  const long tj = (b.j1 - b.j0) < 4 ? (b.j1 - b.j0) : 4;
  return Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<4>, Schedule>({0, b.k0, b.j0, b.i0}, {b.np, b.k1, b.j1, b.i1},
                                                                     {1, 1, tj, b.i1 - b.i0});
}

inline bool box_is_empty(const IndexBox& b) { return b.i1 <= b.i0 || b.j1 <= b.j0 || b.k1 <= b.k0 || b.np <= 0; }

// A launch over the box with tiles handed out by `Schedule`.
template <class Schedule, class Functor>
inline void for_over_box(const std::string& name, const IndexBox& box, const Functor& f) {
  if (box_is_empty(box)) return;
  if (box.patches.extent(0) == 0) return Kokkos::parallel_for(name, box_policy<Schedule>(box), f);
  const IntView1 ids = box.patches;
  Kokkos::parallel_for(name, box_policy<Schedule>(box), KOKKOS_LAMBDA(int q, int k, int j, int i) { f(ids(q), k, j, i); });
}

template <class Functor>
inline void par_for(const std::string& name, const IndexBox& box, const Functor& f) {
  for_over_box<Kokkos::Schedule<Kokkos::Static>>(name, box, f);
}

// The same with tiles handed out dynamically, for kernels whose work gathers in a few
// patches (the ghost-fluid extension: only band cells probe and solve a Riemann problem).
template <class Functor>
inline void par_for_dynamic(const std::string& name, const IndexBox& box, const Functor& f) {
  for_over_box<Kokkos::Schedule<Kokkos::Dynamic>>(name, box, f);
}

// Flat 1D loop, for lists (ghost maps, probes).
template <class Functor>
inline void par_for_1d(const std::string& name, long n, const Functor& f) {
  if (n <= 0) return;
  Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, n), f);
}

// The same with chunks handed out dynamically, for lists whose entries cost unevenly (a ghost
// map of which some patches are skipped).
template <class Functor>
inline void par_for_1d_dynamic(const std::string& name, long n, const Functor& f) {
  if (n <= 0) return;
  Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>(0, n).set_chunk_size(512), f);
}

// Reduction over the same 4D space, tiles handed out by `Schedule`. `Reducer` is a Kokkos
// reducer type (Min, Max, Sum) or a custom reducer; the functor takes (p, k, j, i, value&).
template <class Schedule, class Functor, class Reducer>
inline void reduce_over_box(const std::string& name, const IndexBox& box, const Functor& f, const Reducer& reducer) {
  if (box_is_empty(box)) return;
  if (box.patches.extent(0) == 0) return Kokkos::parallel_reduce(name, box_policy<Schedule>(box), f, reducer);
  const IntView1 ids = box.patches;
  using Value = typename Reducer::value_type;
  Kokkos::parallel_reduce(
      name, box_policy<Schedule>(box), KOKKOS_LAMBDA(int q, int k, int j, int i, Value& v) { f(ids(q), k, j, i, v); },
      reducer);
}

template <class Functor, class Reducer>
inline void par_reduce(const std::string& name, const IndexBox& box, const Functor& f, const Reducer& reducer) {
  reduce_over_box<Kokkos::Schedule<Kokkos::Static>>(name, box, f, reducer);
}

// The same with tiles handed out dynamically, for kernels whose cost varies from cell to cell
// by orders of magnitude: the chemistry of a hot spot against cold crystal. Static tiles gave
// one thread all of a hot quadrant (perf/RESULTS.md).
template <class Functor, class Reducer>
inline void par_reduce_dynamic(const std::string& name, const IndexBox& box, const Functor& f, const Reducer& reducer) {
  reduce_over_box<Kokkos::Schedule<Kokkos::Dynamic>>(name, box, f, reducer);
}

}  // namespace pbxshock
