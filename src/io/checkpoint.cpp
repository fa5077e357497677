// Checkpoint files: conserved variables and the run clock.
#include "io/checkpoint.hpp"

#include <mpi.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/mpi_broadcast.hpp"
#include "core/variables.hpp"
#include "io/hdf5_patch_file.hpp"

namespace pbxshock {

std::vector<PackField> conserved_checkpoint_fields(const Pack5& u, const std::string& prefix) {
  std::vector<PackField> f = {{prefix + "conserved_density", u, cons::density},
                              {prefix + "conserved_momentum_x", u, cons::mom_x},
                              {prefix + "conserved_momentum_y", u, cons::mom_y},
                              {prefix + "conserved_momentum_z", u, cons::mom_z},
                              {prefix + "conserved_energy", u, cons::energy}};
  for (int v = cons::count; v < int(u.extent(1)); ++v) {
    char name[32];
    std::snprintf(name, sizeof(name), "conserved_variable_%02d", v);
    f.push_back({prefix + name, u, v});
  }
  return f;
}

void write_checkpoint(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields, const RunClock& c,
                      const std::vector<double>& patch_costs) {
  // Write to a temporary name and rename only once every rank has written and closed its part
  // without error: a crash or a failed write mid-way never touches the last good checkpoint.
  const std::string tmp = path + ".partial";
  try {
    write_patch_file(tmp, mesh, fields,
                     {{"time", c.time}, {"step", double(c.step)}, {"next_field_time", c.next_field_time},
                      {"field_index", double(c.field_index)}, {"interface_travel", c.interface_travel},
                      {"steps_since_reinitialization", double(c.steps_since_reinitialization)}, {"checkpoint_format", 1.0}},
                     patch_costs);
  } catch (const RunError&) {
    if (mesh.rank() == 0) std::remove(tmp.c_str());  // frees the space a full disk needs
    throw;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  int failed = 0;
  std::string why;
  if (mesh.rank() == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) {
    failed = 1;
    why = std::strerror(errno);
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (failed) {
    broadcast_string(why, 0);
    throw CollectiveRunError("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

long checkpoint_step(const std::string& name) {
  // checkpoint_NNNNNN.h5, at least six digits; anything else (a .partial, a copy) is not one.
  const std::string head = "checkpoint_", tail = ".h5";
  if (name.size() < head.size() + 6 + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

std::string latest_checkpoint(const std::string& dir) {
  std::error_code ec;
  std::string best;
  long best_step = -1;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long step = checkpoint_step(it->path().filename().string());
    if (step > best_step && it->is_regular_file(ec)) {
      best_step = step;
      best = it->path().string();
    }
  }
  return best;
}

RunClock read_checkpoint(const std::string& path, const Mesh& mesh, const std::vector<PackField>& fields) {
  const auto a = read_patch_file(path, mesh, fields);
  for (const char* key : {"time", "step", "next_field_time", "field_index", "checkpoint_format"})
    if (!a.count(key)) throw InputError("Output/restart_from: \"" + path + "\" is not a pbxshock checkpoint (no " + key + ")");
  RunClock c;
  c.time = a.at("time");
  c.step = long(a.at("step"));
  c.next_field_time = a.at("next_field_time");
  c.field_index = long(a.at("field_index"));
  if (a.count("interface_travel")) c.interface_travel = a.at("interface_travel");
  if (a.count("steps_since_reinitialization")) c.steps_since_reinitialization = long(a.at("steps_since_reinitialization"));
  return c;
}

}  // namespace pbxshock
