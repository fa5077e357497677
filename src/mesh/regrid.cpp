// Regridding (mesh/regrid.hpp): flags gathered onto every rank, the replicated forest adapted
// identically everywhere, the old patches moved so that each new leaf's sources lie on one
// rank, the new leaves built there on the host (a regrid is rare; its share of a run is
// measured in perf/), and the result shipped to the partition asked for.
#include "mesh/regrid.hpp"

#include <mpi.h>

#include <stdexcept>
#include <string>

#include "core/scoped_assignment.hpp"
#include "mesh/halo_plan.hpp"
#include "mesh/pack_redistribution.hpp"
#include "mesh/weighted_partition.hpp"

namespace pbxshock {

namespace {

using HostPack = Kokkos::View<Real*****, Layout, Kokkos::HostSpace>;

// Every rank's flags in gid order (each rank's patches are one contiguous range of gids).
std::vector<int> gather_flags(const Mesh& mesh, const std::vector<int>& flags) {
  const std::vector<int>& part = mesh.partition();
  const int nranks = int(part.size()) - 1;
  if (int(flags.size()) != mesh.num_local())
    throw std::logic_error("regrid: " + std::to_string(flags.size()) + " flags for " + std::to_string(mesh.num_local()) +
                           " local patches");
  // A mesh of one rank needs no messages (nor does the whole mesh held by one rank alone
  // among several, as a test of rank independence holds it).
  if (nranks == 1) return flags;
  std::vector<int> counts(nranks), offsets(nranks);
  for (int r = 0; r < nranks; ++r) {
    counts[r] = part[r + 1] - part[r];
    offsets[r] = part[r];
  }
  std::vector<int> all(mesh.tree().size());
  MPI_Allgatherv(flags.data(), int(flags.size()), MPI_INT, all.data(), counts.data(), offsets.data(), MPI_INT,
                 MPI_COMM_WORLD);
  return all;
}

// The old partition with each rank boundary moved down to the start of a family that is to be
// coarsened across it, so that every family lies on one rank (a rank may be left empty).
std::vector<int> family_aligned(const std::vector<int>& partition, const std::vector<LeafSource>& sources, int old_size,
                                int family) {
  std::vector<int> family_start(old_size, -1);
  for (const LeafSource& s : sources)
    if (s.origin == LeafOrigin::coarsened)
      for (int c = 0; c < family; ++c) family_start[s.old_gid + c] = s.old_gid;
  std::vector<int> aligned = partition;
  for (std::size_t r = 1; r + 1 < aligned.size(); ++r)
    if (aligned[r] < old_size && family_start[aligned[r]] >= 0) aligned[r] = family_start[aligned[r]];
  return aligned;
}

// The new leaves built on each rank of the aligned partition: those whose sources it holds.
// The old-to-new order is monotone (adapt keeps Morton order), so they are contiguous.
std::vector<int> built_partition(const std::vector<int>& aligned, const std::vector<LeafSource>& sources) {
  const int nranks = int(aligned.size()) - 1;
  std::vector<int> built(nranks + 1, int(sources.size()));
  built[0] = 0;
  int g = 0;
  for (int r = 1; r <= nranks; ++r) {
    while (g < int(sources.size()) && sources[g].old_gid < aligned[r]) ++g;
    built[r] = g;
  }
  built[nranks] = int(sources.size());
  return built;
}

// The first variable of a pack's species (-1: none, or not a material's state).
int species0_of(const RegridPack& p) { return p.ghosts ? p.ghosts->model.vars.species0 : -1; }

// The parents' ghosts as the pack's solver fills them (its rule), or in the mesh's layout,
// but with the strict limiter in the coarse-fine ghosts (no smooth range): the children are
// bounded by their parents' stencils, ghosts included, and a regrid makes no new extrema.
void fill_pack_ghosts(Mesh& mesh, const RegridPack& p) {
  const ScopedAssignment strict(mesh.halo().map.prolongation_smooth_range, Real(0));
  if (p.ghosts) fill_material_ghosts(mesh.halo(), *p.pack, *p.ghosts);
  else if (p.slope == ProlongationSlope::bit_flags) exchange_bit_flags(mesh.halo(), *p.pack);
  else exchange_halos(mesh.halo(), *p.pack);
}

// New patch `np` (leaf loc) of `out` from old data `in` on the old mesh (its ghosts filled).
void build_leaf(const Mesh& old_mesh, const HostPack& in, const LogicalLocation& loc, const LeafSource& src,
                ProlongationSlope slope, int species0, HostPack& out, int np) {
  const PatchShape& s = old_mesh.shape();
  const int first_old = old_mesh.partition()[old_mesh.rank()];
  const int nv = int(in.extent(1));
  auto local_of = [&](int old_gid) {
    const int lp = old_gid - first_old;
    if (lp < 0 || lp >= old_mesh.num_local()) throw std::logic_error("regrid: a source patch is not on this rank");
    return lp;
  };
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const int cell[3] = {i, j, k};
        const int ok = k + s.ng[2], oj = j + s.ng[1], oi = i + s.ng[0];
        if (src.origin == LeafOrigin::kept) {
          const int q = local_of(src.old_gid);
          for (int v = 0; v < nv; ++v) out(np, v, ok, oj, oi) = in(q, v, ok, oj, oi);
          continue;
        }
        if (src.origin == LeafOrigin::refined) {
          // The parent cell of this fine cell, and which child of it the cell is.
          const int q = local_of(src.old_gid);
          const LogicalLocation& parent = old_mesh.tree().leaf(src.old_gid);
          int pc[3] = {0, 0, 0}, child[3] = {0, 0, 0};
          for (int d = 0; d < s.dim; ++d) {
            const long fine = loc.lx[d] * s.n[d] + cell[d];
            pc[d] = int((fine >> 1) - parent.lx[d] * s.n[d]) + s.ng[d];
            child[d] = int(fine & 1);
          }
          auto at = [&](int v, int ox, int oy, int oz) { return in(q, v, pc[2] + oz, pc[1] + oy, pc[0] + ox); };
          prolong_state(at, s.dim, nv, species0, child[0], child[1], child[2], slope,
                        [&](int v, Real value) { out(np, v, ok, oj, oi) = value; });
          continue;
        }
        // Coarsened: the mean of the 2^dim children, all in one old child patch (n is even).
        LogicalLocation child_loc;
        child_loc.level = loc.level + 1;
        int fc[3] = {0, 0, 0};
        for (int d = 0; d < s.dim; ++d) {
          const long fine = 2 * (loc.lx[d] * s.n[d] + cell[d]);
          child_loc.lx[d] = fine / s.n[d];
          fc[d] = int(fine - child_loc.lx[d] * s.n[d]) + s.ng[d];
        }
        const int q = local_of(old_mesh.tree().find(child_loc));
        for (int v = 0; v < nv; ++v) {
          auto at = [&](int ox, int oy, int oz) { return in(q, v, fc[2] + oz, fc[1] + oy, fc[0] + ox); };
          out(np, v, ok, oj, oi) = slope == ProlongationSlope::bit_flags ? restricted_bits(at, s.dim) : restricted_value(at, s.dim);
        }
      }
}

}  // namespace

RegridResult regrid(Mesh& mesh, const std::vector<int>& flags, const std::vector<RegridPack>& packs,
                    const std::vector<int>& partition) {
  const int rank = mesh.rank(), nranks = int(mesh.partition().size()) - 1;
  const int old_size = mesh.tree().size();
  ReplicatedForest tree = mesh.replicated_tree();
  const std::vector<LeafSource> sources = tree.adapt(gather_flags(mesh, flags));
  const int family = 1 << mesh.shape().dim;

  std::vector<Pack5*> pack_list;
  for (const RegridPack& p : packs) {
    if (p.ghosts && p.ghosts->model.vars.nvar != int(p.pack->extent(1)))
      throw std::logic_error("regrid: pack " + p.pack->label() + " holds " + std::to_string(p.pack->extent(1)) +
                             " variables, its ghost rule's layout " + std::to_string(p.ghosts->model.vars.nvar));
    pack_list.push_back(p.pack);
  }
  const std::vector<int> aligned = family_aligned(mesh.partition(), sources, old_size, family);
  if (aligned != mesh.partition()) redistribute_patches(mesh, aligned, pack_list);
  // The parents' ghost cells hold the slopes' neighbours at their patch edges.
  for (const RegridPack& p : packs) fill_pack_ghosts(mesh, p);

  const std::vector<int> built = built_partition(aligned, sources);
  RegridResult result;
  result.mesh = std::make_unique<Mesh>(mesh.spec(), mesh.boundaries(), rank, nranks, mesh.vars(), tree, built);
  const Mesh& fresh = *result.mesh;
  for (const RegridPack& p : packs) {
    const HostPack in = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), *p.pack);
    Pack5 next(p.pack->label(), fresh.num_local(), p.pack->extent(1), p.pack->extent(2), p.pack->extent(3),
               p.pack->extent(4));
    HostPack out = Kokkos::create_mirror_view(next);
    for (int np = 0; np < fresh.num_local(); ++np) {
      const int gid = fresh.local_gids()[np];
      build_leaf(mesh, in, fresh.tree().leaf(gid), sources[gid], p.slope, species0_of(p), out, np);
    }
    Kokkos::deep_copy(next, out);
    *p.pack = next;
  }
  const std::vector<int> target =
      partition.empty() ? partition_by_weight(std::vector<double>(tree.size(), 1.0), nranks) : partition;
  if (target != built) redistribute_patches(*result.mesh, target, pack_list);
  for (const RegridPack& p : packs) fill_pack_ghosts(*result.mesh, p);
  for (const LeafSource& s : sources)
    (s.origin == LeafOrigin::kept ? result.kept : s.origin == LeafOrigin::refined ? result.refined : result.coarsened)++;
  return result;
}

}  // namespace pbxshock
