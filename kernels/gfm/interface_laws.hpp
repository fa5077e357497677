// How each pair of materials meets (issue 9, item 3; SPEC §4), on the device: bonded with a
// cohesive strength, or unilateral (never bonded, or debonded). The ghost-fluid extension asks
// interface_transmits at every ghost cell whose probe across finds the other material:
//   bonded here:  a frictionless contact that also carries tension, up to the cohesive
//                 strength; beyond it the point debonds for good (the cell's bit is set)
//                 and is a pair of free surfaces from then on;
//   unilateral:   a frictionless contact only while the surfaces touch (gap at most
//                 contact_gap) and the contact is not in tension; otherwise two free
//                 surfaces. Surfaces that meet again while approaching are closed by
//                 contact_closure.hpp, so the pair is a contact again (contact on closure).
// Memory of debonding is one value per cell (`state`, a bit per pair: set = not bonded there),
// carried along with the interface by interface_state_transport.hpp. A tension below
// tension_floor (1e-8 of the stiffer side's rho c^2, ~100 Pa for HMX) counts as none, so the
// round-off stress of an interface at rest never debonds a bond without cohesion.
#pragma once
#include "gfm/ghost_fluid_materials.hpp"
#include "gfm/interface_riemann.hpp"

namespace pbxshock {

constexpr int max_material_pairs = max_materials * (max_materials - 1) / 2;
static_assert(max_material_pairs <= 30, "the per-cell bond state holds one bit per pair in an exactly stored integer");

// The pair's index, the same whatever the number of materials: (0,1) 0, (0,2) 1, (0,3) 2, (1,2) 3...
KOKKOS_INLINE_FUNCTION int material_pair(int a, int b) {
  const int lo = a < b ? a : b, hi = a < b ? b : a;
  return lo * (2 * max_materials - lo - 1) / 2 + (hi - lo - 1);
}

KOKKOS_INLINE_FUNCTION bool pair_unbonded(Real state, int pair) { return (int(state) >> pair) & 1; }
KOKKOS_INLINE_FUNCTION Real with_pair_unbonded(Real state, int pair) { return Real(int(state) | (1 << pair)); }

constexpr Real tension_floor_fraction = 1e-8;

struct InterfaceLaws {
  bool bonded[max_material_pairs];            // at the start; false: never bonded
  Real cohesive_strength[max_material_pairs];  // Pa, of a bonded pair
  Real contact_gap = 0;                        // m: unilateral surfaces closer than this touch
  Pack5 state;                                 // (patch, 0, k, j, i): the bits
};

// Whether the contact state `contact` between materials m and k is what the interface carries
// at a cell of the given bond state, with `gap` (m) between the surfaces and the stiffer
// side's rho c^2; sets *debond where a bonded point breaks now.
KOKKOS_INLINE_FUNCTION bool interface_transmits(const InterfaceLaws& laws, int m, int k, Real state, Real gap,
                                                Real stiffness, const InterfaceState& contact, bool* debond) {
  const int pair = material_pair(m, k);
  const Real floor = tension_floor_fraction * stiffness;
  *debond = false;
  if (laws.bonded[pair] && !pair_unbonded(state, pair)) {
    if (debonds(contact, laws.cohesive_strength[pair] + floor)) {
      *debond = true;
      return false;
    }
    return true;
  }
  return gap <= laws.contact_gap && contact.sigma_nn <= floor;
}

}  // namespace pbxshock
