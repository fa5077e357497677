// The chemistry sub-step of the Strang splitting (SPEC §3): every interior cell of a reactive
// material integrates its Tarver system over dt at fixed density, then rho Y_i and rho E take
// the new values (rho e += rho (e_th,new - e_th,old): the heat of reaction). A cell whose
// integration fails is left unchanged and counted; the caller reports the first one. The
// kernel can also add up each patch's RKF45 substeps: the measured cost per patch that a load
// balancer weighs patches by (mesh/weighted_partition.hpp), since a reacting patch costs many
// times a cold one.
#pragma once
#include "core/patch_shape.hpp"
#include "material/material.hpp"

namespace pbxshock {

// Per local patch: accepted + rejected RKF45 substeps of its cells, summed.
using PatchSubstepView = Kokkos::View<long*, Layout, MemSpace>;

struct ChemistryStepReport {
  long failed_cells = 0;
  long first_failed = -1;  // flat (patch, k, j, i) index of one failed cell, -1 if none
  int most_substeps = 0;   // largest accepted + rejected substep count of any cell
};

// With a levelset pack phi (patch, material, k, j, i) and material >= 0, only the cells of that
// material (phi >= 0) react: its ghost and far cells are rewritten before they are read again
// (gfm/ghost_fluid_extension.hpp), and a ghost state burning would cost substeps, or fail,
// for nothing.
// patch_substeps, when given (one entry per patch of u): each patch's substeps are added to it.
ChemistryStepReport react(const MaterialModel& m, const PatchShape& shape, const Pack5& u, Real dt,
                          const Pack5& phi = Pack5(), int material = -1,
                          const PatchSubstepView& patch_substeps = PatchSubstepView());

}  // namespace pbxshock
