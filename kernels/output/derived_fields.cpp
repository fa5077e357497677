// Kernels for the derived output fields, over whole patches or at probe cells.
#include "output/derived_fields.hpp"

#include "core/variables.hpp"
#include "flux/euler_flux.hpp"

namespace pbxshock {

namespace {
KOKKOS_INLINE_FUNCTION void derive(const EosParams& eos, const Real* q, Real* f) {
  const Primitive w = primitive_from_conserved(eos, q);
  f[0] = w.rho;
  for (int d = 0; d < 3; ++d) f[1 + d] = w.u[d];
  f[4] = w.p;
  f[5] = eos_internal_energy(eos, w.rho, w.p);
  f[6] = eos_temperature(eos, w.rho, w.p);
  f[7] = math::sqrt(w.c2 > 0 ? w.c2 : 0.0);
}
}  // namespace

void compute_output_fields(const EosParams& eos, const PatchShape& shape, const Pack5& u, const Pack5& out) {
  par_for("output_fields", interior_box(int(u.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real q[cons::count], f[num_output_fields];
    for (int v = 0; v < cons::count; ++v) q[v] = u(p, v, k, j, i);
    derive(eos, q, f);
    for (int n = 0; n < num_output_fields; ++n) out(p, n, k, j, i) = f[n];
  });
}

void gather_output_fields(const EosParams& eos, const Pack5& u, const IntView2& cells, const RealView2& values) {
  par_for_1d("gather_output_fields", long(cells.extent(0)), KOKKOS_LAMBDA(const long n) {
    const int p = cells(n, 0), k = cells(n, 1), j = cells(n, 2), i = cells(n, 3);
    PBX_DEVICE_ASSERT(p >= 0 && p < int(u.extent(0)) && k < int(u.extent(2)) && j < int(u.extent(3)) && i < int(u.extent(4)),
                      "probe cell outside the pack");
    Real q[cons::count], f[num_output_fields];
    for (int v = 0; v < cons::count; ++v) q[v] = u(p, v, k, j, i);
    derive(eos, q, f);
    for (int m = 0; m < num_output_fields; ++m) values(n, m) = f[m];
  });
}

}  // namespace pbxshock
