// The memory a run will need, computed from the deck alone before anything is allocated, so
// that a mesh too large for the machine is refused with a message (preflight) instead of
// ending in std::bad_alloc or the kernel's OOM killer. Every item mirrors an allocation made
// by Mesh, HydroSolver, GhostFluidSolver, the run models or the probes
// (unit_tests/test_preflight.cpp checks the Kokkos views byte for byte against what a run
// allocates, uniform and refined, one material and several, and the host structures against
// the heap's growth).
#pragma once
#include <string>
#include <vector>

#include "material/material.hpp"
#include "mesh/mesh.hpp"
#include "run/run_config.hpp"

namespace pbxshock {

struct MemoryItem {
  std::string what;
  double bytes = 0;
  bool view = false;       // a Kokkos View (device memory on a GPU build), else host heap
  bool transient = false;  // lives only during setup or one output write
};

struct MemoryEstimate {
  double patches = 0;        // patches in the whole mesh
  double local_patches = 0;  // patches on the rank the items describe
  std::vector<MemoryItem> items;
  // Peak bytes of that rank: everything that persists plus the largest transient.
  double per_rank() const;
  // Persistent Kokkos View bytes of that rank (what the unit test measures exactly).
  double views() const;
  double item(const std::string& what) const;  // bytes of one item, 0 if absent
};

// The estimate for a rank holding `local_patches` of the mesh's patches (all of them with
// one rank). Halo buffers are counted as if every ghost cell came from another rank when
// nranks > 1 (an upper bound: the true share depends on the partition's surface).
// tables: a refined mesh's halo and flux-correction lengths on that rank (Mesh::table_sizes,
// or counted for a tree not yet built: count_halo_tables, count_flux_correction_tables);
// without them, those of a uniform mesh (no prolongation, no coarse-fine face).
MemoryEstimate estimate_memory(const MeshSpec& mesh, const MaterialModel& material, const std::vector<ProbeSpec>& probes,
                               int nranks, double local_patches, const MeshTableSizes* tables = nullptr);

// Patches in the mesh, as a double (a too-large mesh can exceed any integer type's range).
double mesh_patches(const MeshSpec& mesh);
// Patches the mesh's block partition gives `rank` (owner = floor(gid * nranks / total)).
long patches_of_rank(long total_patches, int nranks, int rank);
// The peak bytes of each rank summed over the run.
double estimate_total_memory(const MeshSpec& mesh, const MaterialModel& material, const std::vector<ProbeSpec>& probes,
                             int nranks);

// The estimate of the run a deck describes: estimate_memory for one Material; with Materials,
// every material's solver and output packs, the levelsets, the ghost-fluid solver's fields
// and the composite output. Checked byte for byte, uniform and refined, with one material
// and with several (MemoryEstimate.RunEstimateMatchesMaterialsAndRefinedMeshes).
MemoryEstimate estimate_run_memory(const RunConfig& config, int nranks, double local_patches,
                                   const MeshTableSizes* tables = nullptr);
double estimate_total_run_memory(const RunConfig& config, int nranks);

// "21.4 TB", "512 MB", "3.1 kB" (decimal units, as df and free -H print them).
std::string byte_text(double bytes);

}  // namespace pbxshock
