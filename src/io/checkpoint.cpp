// Checkpoint files: conserved variables and the run clock.
#include "io/checkpoint.hpp"

#include <mpi.h>

#include <cstdio>

#include "core/error.hpp"
#include "core/variables.hpp"
#include "io/hdf5_patch_file.hpp"

namespace pbxshock {

namespace {
// Every variable of the pack: the five hydro ones by name, then the material's branch
// stresses and species as conserved_variable_NN (their meaning is the deck's layout).
std::vector<PackField> conserved_fields(const Pack5& u) {
  std::vector<PackField> f = {{"conserved_density", u, cons::density}, {"conserved_momentum_x", u, cons::mom_x},
                              {"conserved_momentum_y", u, cons::mom_y}, {"conserved_momentum_z", u, cons::mom_z},
                              {"conserved_energy", u, cons::energy}};
  for (int v = cons::count; v < int(u.extent(1)); ++v) {
    char name[32];
    std::snprintf(name, sizeof(name), "conserved_variable_%02d", v);
    f.push_back({name, u, v});
  }
  return f;
}
}  // namespace

void write_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& u, const RunClock& c) {
  // Write to a temporary name and rename, so a crash mid-write never destroys the last good one.
  const std::string tmp = path + ".partial";
  write_patch_file(tmp, mesh, conserved_fields(u),
                   {{"time", c.time}, {"step", double(c.step)}, {"next_field_time", c.next_field_time},
                    {"field_index", double(c.field_index)}, {"checkpoint_format", 1.0}});
  MPI_Barrier(MPI_COMM_WORLD);
  if (mesh.rank() == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) throw RunError("cannot rename " + tmp + " to " + path);
  MPI_Barrier(MPI_COMM_WORLD);
}

RunClock read_checkpoint(const std::string& path, const Mesh& mesh, const Pack5& u) {
  const auto a = read_patch_file(path, mesh, conserved_fields(u));
  for (const char* key : {"time", "step", "next_field_time", "field_index", "checkpoint_format"})
    if (!a.count(key)) throw InputError("Output/restart_from: \"" + path + "\" is not a pbxshock checkpoint (no " + key + ")");
  RunClock c;
  c.time = a.at("time");
  c.step = long(a.at("step"));
  c.next_field_time = a.at("next_field_time");
  c.field_index = long(a.at("field_index"));
  return c;
}

}  // namespace pbxshock
