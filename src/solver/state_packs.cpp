// Allocation of the state packs.
#include "solver/state_packs.hpp"

#include <string>

namespace pbxshock {

StatePacks allocate_state(int np, int nmat, int nvar, const PatchShape& s) {
  StatePacks st;
  for (int m = 0; m < nmat; ++m)
    st.material.push_back(Pack5("material_" + std::to_string(m), np, nvar, s.total(2), s.total(1), s.total(0)));
  st.levelset = Pack5("levelset", np, nmat, s.total(2), s.total(1), s.total(0));
  // A single material fills everything: its levelset is positive everywhere.
  Kokkos::deep_copy(st.levelset, 1.0);
  return st;
}

}  // namespace pbxshock
