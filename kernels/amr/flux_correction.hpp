// Flux correction at coarse-fine faces (Berger & Colella, JCP 82 (1989); the form AthenaK
// uses without subcycling): where a coarse patch meets finer ones, the coarse face flux its
// rates used is replaced by the mean of the fine face fluxes over the same face, so that
// what leaves one side enters the other and the mesh conserves mass, momentum and energy.
// The face fluxes come from the flux kernel's store of patch-boundary faces
// (flux/split_flux_divergence.hpp: boundary_face_fluxes); one global time step and no
// subcycling make the correction a plain replacement in every RK stage. Built on the host
// from the forest (src/mesh/flux_correction_plan.cpp), run here on the device.
#pragma once
#include "core/types.hpp"
#include "core/patch_shape.hpp"
#include "flux/transported_variables.hpp"

namespace pbxshock {

// Column layout of FluxCorrectionMap::entries: one coarse face cell at a coarse-fine face.
// a, b: the face cell's interior indices across dir (as in boundary_face_fluxes: j, k for x;
// i, k for y; i, j for z), side: the coarse patch's face (0 low, 1 high). src_patch: the local
// fine patch whose face fluxes cover it (its face 1 - side), with src_a, src_b its lowest fine
// face; or remote_flux_source, and src_a is the slot of the received mean.
namespace flux_fix_col {
constexpr int dst_patch = 0, dir = 1, side = 2, a = 3, b = 4, src_patch = 5, src_a = 6, src_b = 7, count = 8;
}
constexpr int remote_flux_source = -1;

// Column layout of the send list: a fine patch's face cells whose mean another rank's coarse
// patch needs: local fine patch, dir, its face (0 low, 1 high), lowest fine face a, b.
namespace flux_send_col {
constexpr int patch = 0, dir = 1, side = 2, a = 3, b = 4, count = 5;
}

struct FluxCorrectionMap {
  IntView2 entries;           // (n, flux_fix_col::count), grouped by dir: x first, then y, z
  long dir_offset[4] = {0, 0, 0, 0};  // entries of dir d: [dir_offset[d], dir_offset[d + 1])
  RealView1 recv_buffer;      // received means, nv consecutive values per slot
  long size() const { return long(entries.extent(0)); }
};

// The face fluxes of one material along each direction (boundary_face_fluxes); those beyond
// the mesh's dimensions are left empty.
struct BoundaryFaces {
  Pack5 dir[3];
};

// Writes into `buffer` the mean over the 2^(dim-1) fine faces of each send entry, the first
// tv.count transported variables, nv = tv.count values per entry.
void pack_fine_face_means(const IntView2& send_entries, const BoundaryFaces& faces, int dim, int nv,
                          const RealView1& buffer);

// du += (F_fine - F_coarse) / dx on the low face's cell, and the negative on the high face's,
// for every entry: the coarse cells' rates then use the fine fluxes. Each direction runs in
// its own pass, so a corner cell corrected along two axes is written by one thread at a time.
void correct_coarse_fine_rates(const FluxCorrectionMap& map, const BoundaryFaces& faces, const TransportedVariables& tv,
                               const PatchShape& shape, const RealView2& dx, const Pack5& du);

}  // namespace pbxshock
