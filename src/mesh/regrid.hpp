// Regridding: the forest adapted by per-patch flags, and the data of every pack carried onto
// the new leaves. A kept leaf is copied, a refined one prolonged from its old parent (limited
// for a state, central for a levelset: kernels/amr/coarse_fine_ops.hpp), a
// coarsened one restricted from its old children. Both operators conserve, so mass, momentum
// and energy are unchanged by a regrid to round-off.
//
// Across ranks: the rank boundaries are first moved to family boundaries (a family to be
// coarsened then lies on one rank), the patches shipped there (mesh/pack_redistribution.hpp),
// every new leaf built on the rank that holds its sources, and the result shipped to the
// partition asked for.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "amr/coarse_fine_ops.hpp"
#include "mesh/material_ghost_fill.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

struct RegridPack {
  Pack5* pack;              // (local patch, var, k, j, i) over the mesh's local patches; replaced
  ProlongationSlope slope;  // limited for a state, central for a levelset
  // A material's state: the rule its solver fills its ghosts by (its own layout, so a wall
  // flips its shear stresses; its own piston inflow; its free-surface release). The parents'
  // ghost cells are filled by it before they are prolonged, and its rho and rho Y_i share a
  // limiter factor. Without one the mesh's halo layout fills them, as for a gas (a levelset),
  // or exchange_bit_flags (the bond bits, slope bit_flags).
  std::optional<MaterialGhostFill> ghosts = std::nullopt;
};

struct RegridResult {
  std::unique_ptr<Mesh> mesh;
  long kept = 0, refined = 0, coarsened = 0;  // new leaves of each origin, over every rank
};

// Collective. flags: one per local patch of `mesh` (+1 refine, 0 keep, -1 coarsen; adapt()
// refines further and withdraws coarsenings as 2:1 balance requires). partition: the new
// mesh's owners (nranks + 1 offsets over the new gids), or empty for the block partition.
// `mesh` may be repartitioned on the way and must not be used after; every pack is replaced
// by one over the new mesh's local patches, ghosts filled.
RegridResult regrid(Mesh& mesh, const std::vector<int>& flags, const std::vector<RegridPack>& packs,
                    const std::vector<int>& partition = {});

}  // namespace pbxshock
