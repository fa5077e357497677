// Kernel of the chemistry sub-step.
#include "chemistry/chemistry_step.hpp"

#include <Kokkos_ScatterView.hpp>

#include "core/par_for.hpp"

namespace pbxshock {

namespace detail {
struct ChemistryTally {
  long failed, first;
  int most;
  KOKKOS_INLINE_FUNCTION ChemistryTally() : failed(0), first(-1), most(0) {}
  KOKKOS_INLINE_FUNCTION void add(const ChemistryTally& o) {
    failed += o.failed;
    if (o.first >= 0 && (first < 0 || o.first < first)) first = o.first;
    if (o.most > most) most = o.most;
  }
  KOKKOS_INLINE_FUNCTION ChemistryTally& operator+=(const ChemistryTally& o) { add(o); return *this; }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile ChemistryTally& o) volatile {
    failed += o.failed;
    if (o.first >= 0 && (first < 0 || o.first < first)) first = o.first;
    if (o.most > most) most = o.most;
  }
};
}  // namespace detail
}  // namespace pbxshock

namespace Kokkos {
template <>
struct reduction_identity<pbxshock::detail::ChemistryTally> {
  KOKKOS_FORCEINLINE_FUNCTION static pbxshock::detail::ChemistryTally sum() { return pbxshock::detail::ChemistryTally(); }
};
}  // namespace Kokkos

namespace pbxshock {

ChemistryStepReport react(const MaterialModel& m, const PatchShape& shape, const Pack5& u, Real dt, const Pack5& phi,
                          int material, const PatchSubstepView& patch_substeps) {
  ChemistryStepReport rep;
  if (!m.reactive || dt <= 0) return rep;
  const VarLayout v = m.vars;
  const long nk = long(u.extent(2)), nj = long(u.extent(3)), ni = long(u.extent(4));
  using detail::ChemistryTally;
  ChemistryTally total;
  const Real T_frozen = frozen_temperature(m.tarver, dt);
  const bool count_per_patch = patch_substeps.extent(0) > 0;
  // Every cell of a patch adds to one counter: an atomic per cell slowed the kernel by 8 %
  // where each cell takes one substep (BM_TarverRkf45/1000). A ScatterView gives each OpenMP
  // thread its own copy, summed at the end (and falls back to atomics on a GPU).
  Kokkos::Experimental::ScatterView<long*, Layout, ExecSpace> substeps_by_patch(
      count_per_patch ? patch_substeps : PatchSubstepView("patch_substeps_unused", 0));
  par_reduce_dynamic(  // a hot spot costs thousands of times a cold cell
      "chemistry", interior_box(int(u.extent(0)), shape),
      KOKKOS_LAMBDA(int p, int k, int j, int i, ChemistryTally& t) {
        if (material >= 0 && !(phi(p, material, k, j, i) >= 0)) return;
        CellThermo c = pack_cell_thermo(v, u, p, k, j, i);
        const Real rho = c.rho;
        Real* Y = c.Y;
        Real e_th = c.e - eos_cold_energy(m.eos, rho);
        const Real e_th0 = e_th;
        const ChemistryResult r = integrate_chemistry(m.tarver, m.thermal, m.chemistry, Y, e_th, dt, T_frozen);
        const int used = r.substeps + r.rejected;
        if (used > t.most) t.most = used;
        if (count_per_patch && used > 0) substeps_by_patch.access()(p) += long(used);
        if (!r.ok) {
          t.failed += 1;
          const long flat = ((long(p) * nk + k) * nj + j) * ni + i;
          if (t.first < 0 || flat < t.first) t.first = flat;
          return;
        }
        if (r.substeps == 0) return;  // frozen: unchanged
        for (int s = 0; s < tarver_species; ++s) u(p, v.species0 + s, k, j, i) = rho * Y[s];
        u(p, cons::energy, k, j, i) += rho * (e_th - e_th0);
      },
      Kokkos::Sum<ChemistryTally>(total));
  if (count_per_patch) {
    PatchSubstepView sum_into = patch_substeps;  // contribute() takes a non-const handle
    Kokkos::Experimental::contribute(sum_into, substeps_by_patch);
  }
  rep.failed_cells = total.failed;
  rep.first_failed = total.first;
  rep.most_substeps = total.most;
  return rep;
}

}  // namespace pbxshock
