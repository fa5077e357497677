// The component-wise instantiations of the flux pencil kernel (flux/flux_pencil_kernel.hpp),
// and the entry point that picks the variant the deck asked for.
#include "flux/flux_pencil_kernel.hpp"

#include <stdexcept>

namespace pbxshock {

template <int DIR>
void add_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape, const Pack5& u,
                         const RealView2& dx, const Pack5& du, bool accumulate, Real stage_dt,
                         const PatchSet& patches, const Pack5& boundary_faces) {
  if (boundary_faces.data() != nullptr) {
    const Pack5 expected = boundary_face_fluxes(mat, shape, DIR, 0);
    for (int r = 1; r < 5; ++r)
      if (boundary_faces.extent(r) != expected.extent(r) || boundary_faces.extent(0) < u.extent(0))
        throw std::logic_error("add_flux_divergence: boundary face fluxes shaped for another mesh or material");
  }
  if (scheme.characteristic)
    return add_characteristic_flux_divergence<DIR>(mat, scheme, shape, u, dx, du, accumulate, stage_dt, patches, boundary_faces);
  flux_pencil::flux_divergence_variant<DIR, false>(mat, scheme, shape, u, dx, du, accumulate, stage_dt, patches, boundary_faces);
}

Pack5 boundary_face_fluxes(const MaterialModel& mat, const PatchShape& shape, int dir, int np) {
  const int a = dir == 0 ? shape.n[1] : shape.n[0], b = dir == 2 ? shape.n[1] : shape.n[2];
  return Pack5("boundary_face_fluxes", np, 2, transported_variables(mat.vars).count, a, b);
}

template void add_flux_divergence<0>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);
template void add_flux_divergence<1>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);
template void add_flux_divergence<2>(const MaterialModel&, const SchemeParams&, const PatchShape&, const Pack5&,
                                     const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);

}  // namespace pbxshock
