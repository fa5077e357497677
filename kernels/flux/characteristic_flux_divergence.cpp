// The characteristic-wise instantiations of the flux pencil kernel
// (flux/flux_pencil_kernel.hpp): a translation unit of their own, so the two variants compile
// in parallel.
#include "flux/flux_pencil_kernel.hpp"

namespace pbxshock {

template <int DIR>
void add_characteristic_flux_divergence(const MaterialModel& mat, const SchemeParams& scheme, const PatchShape& shape,
                                        const Pack5& u, const RealView2& dx, const Pack5& du, bool accumulate,
                                        Real stage_dt, const PatchSet& patches, const Pack5& boundary_faces) {
  flux_pencil::flux_divergence_variant<DIR, true>(mat, scheme, shape, u, dx, du, accumulate, stage_dt, patches, boundary_faces);
}

template void add_characteristic_flux_divergence<0>(const MaterialModel&, const SchemeParams&, const PatchShape&,
                                                    const Pack5&, const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);
template void add_characteristic_flux_divergence<1>(const MaterialModel&, const SchemeParams&, const PatchShape&,
                                                    const Pack5&, const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);
template void add_characteristic_flux_divergence<2>(const MaterialModel&, const SchemeParams&, const PatchShape&,
                                                    const Pack5&, const RealView2&, const Pack5&, bool, Real,
                                     const PatchSet&, const Pack5&);

}  // namespace pbxshock
