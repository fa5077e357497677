// The halo exchange: device pack, MPI messages through host mirrors (which alias the device
// views on Serial and OpenMP, and are real copies on a GPU build), then the ghost-fill kernel.
#include <stdexcept>
#include <string>

#include "mesh/halo_plan.hpp"
#include "mesh/peer_messages.hpp"

namespace pbxshock {

void exchange_halos(HaloPlan& plan, const Pack5& u, GhostLayers layers) {
  // A pack narrower than the plan's layout has no stress slots of its own to flip.
  VarLayout vars = plan.map.vars;
  if (int(u.extent(1)) != vars.nvar) {
    vars = VarLayout();
    vars.nvar = int(u.extent(1));
  }
  exchange_halos(plan, u, vars, IntView1(), layers);
}

namespace {

void exchange(HaloPlan& plan, const Pack5& u, const VarLayout& vars, const IntView1& only_patches, GhostLayers layers,
              const IntView1& deep_patches, PackValues values, const std::string& caller) {
  // The layout's stress slots are flipped at walls: it must be the pack's own.
  if (int(u.extent(1)) >= cons::count && vars.nvar != int(u.extent(1)))
    throw std::logic_error(caller + ": a pack of " + std::to_string(u.extent(1)) + " variables with a layout of " +
                           std::to_string(vars.nvar));
  // The plan's buffers hold vars.nvar values per cell: a pack with more would overrun them.
  if (int(u.extent(1)) > plan.map.vars.nvar)
    throw std::logic_error(caller + ": a pack of " + std::to_string(u.extent(1)) +
                           " variables through a halo plan built for " + std::to_string(plan.map.vars.nvar));
  if (!plan.sends.empty() || !plan.recvs.empty()) {
    const int nv = int(u.extent(1));
    pack_halo_sends(plan.send_entries, u, plan.send_buffer, values);
    constexpr int halo_tag = 17;
    exchange_device_buffers(plan.sends, plan.send_buffer, plan.recvs, plan.map.recv_buffer, nv, halo_tag);
  }
  fill_ghosts(plan.map, u, vars, only_patches, layers, deep_patches, values);
}

}  // namespace

void exchange_halos(HaloPlan& plan, const Pack5& u, const VarLayout& vars, const IntView1& only_patches,
                    GhostLayers layers, const IntView1& deep_patches) {
  exchange(plan, u, vars, only_patches, layers, deep_patches, PackValues::continuous, "exchange_halos");
}

void exchange_bit_flags(HaloPlan& plan, const Pack5& u) {
  if (int(u.extent(1)) >= cons::count)
    throw std::logic_error("exchange_bit_flags: a pack of " + std::to_string(u.extent(1)) +
                           " variables is a material's state, not bit flags");
  VarLayout vars;
  vars.nvar = int(u.extent(1));
  exchange(plan, u, vars, IntView1(), GhostLayers::all, IntView1(), PackValues::bit_flags, "exchange_bit_flags");
}

}  // namespace pbxshock
