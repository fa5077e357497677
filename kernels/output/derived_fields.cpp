// Kernels for the derived output fields, over whole patches or at probe cells.
#include "output/derived_fields.hpp"

#include "core/par_for.hpp"
#include "flux/material_flux.hpp"

namespace pbxshock {

namespace {
const char* stress_names[6] = {"stress_dev_xx", "stress_dev_yy", "stress_dev_zz", "stress_dev_xy", "stress_dev_xz", "stress_dev_yz"};
const char* species_names[tarver_species] = {"mass_fraction_hmx", "mass_fraction_fragments", "mass_fraction_intermediate_gases",
                                             "mass_fraction_final_gases"};

// Writes the fields of one cell; returns how many.
KOKKOS_INLINE_FUNCTION int derive(const MaterialModel& m, const FluxModel& fm, const Real* q, Real* f) {
  const Primitive w = primitive_from_conserved(fm, q);
  Real Y[tarver_species];
  cell_mass_fractions(m.vars, q, Y);
  f[0] = w.rho;
  for (int d = 0; d < 3; ++d) f[1 + d] = w.u[d];
  f[4] = w.p;
  f[5] = w.e;
  f[6] = material_temperature(m, w.rho, w.e, Y);
  f[7] = math::sqrt(w.c2 > 0 ? w.c2 : 0.0);
  int n = 8;
  const int ns = m.vars.n_stress;
  if (ns > 0) {
    for (int c = 0; c < ns; ++c) f[n++] = w.S[c];
    f[n++] = math::sqrt(1.5 * stress_contraction(w.S, ns));
  }
  if (m.vars.has_species())
    for (int s = 0; s < tarver_species; ++s) f[n++] = Y[s];
  return n;
}
}  // namespace

std::vector<OutputField> output_fields(const MaterialModel& m) {
  std::vector<OutputField> f = {{"density", "kg/m^3"}, {"velocity_x", "m/s"}, {"velocity_y", "m/s"},
                                {"velocity_z", "m/s"}, {"pressure", "Pa"},   {"specific_internal_energy", "J/kg"},
                                {"temperature", "K"},  {"sound_speed", "m/s"}};
  if (m.vars.n_stress > 0) {
    for (int c = 0; c < m.vars.n_stress; ++c) f.push_back({stress_names[c], "Pa"});
    f.push_back({"von_mises_stress", "Pa"});
  }
  if (m.vars.has_species())
    for (const char* s : species_names) f.push_back({s, ""});
  return f;
}

void compute_output_fields(const MaterialModel& m, const PatchShape& shape, const Pack5& u, const Pack5& out) {
  const int nvar = m.vars.nvar;
  const FluxModel fm = flux_model(m);
  par_for("output_fields", interior_box(int(u.extent(0)), shape), KOKKOS_LAMBDA(int p, int k, int j, int i) {
    Real q[max_flux_variables], f[max_output_fields];
    for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
    const int n = derive(m, fm, q, f);
    for (int c = 0; c < n; ++c) out(p, c, k, j, i) = f[c];
  });
}

void gather_output_fields(const MaterialModel& m, const Pack5& u, const IntView2& cells, const RealView2& values) {
  const int nvar = m.vars.nvar;
  const FluxModel fm = flux_model(m);
  par_for_1d("gather_output_fields", long(cells.extent(0)), KOKKOS_LAMBDA(const long n) {
    const int p = cells(n, 0), k = cells(n, 1), j = cells(n, 2), i = cells(n, 3);
    PBX_DEVICE_ASSERT(p >= 0 && p < int(u.extent(0)) && k < int(u.extent(2)) && j < int(u.extent(3)) && i < int(u.extent(4)),
                      "probe cell outside the pack");
    Real q[max_flux_variables], f[max_output_fields];
    for (int v = 0; v < nvar; ++v) q[v] = u(p, v, k, j, i);
    const int count = derive(m, fm, q, f);
    for (int c = 0; c < count; ++c) values(n, c) = f[c];
  });
}

}  // namespace pbxshock
