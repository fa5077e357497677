// Output-directory checks with std::filesystem's error codes (never its exceptions, whose
// text names the library call rather than the problem) and a probe file written with POSIX
// calls, so a full disk or a read-only mount shows up before the run, not after its setup.
#include "io/output_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.hpp"

namespace pbxshock {

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

// Writes and removes one small file in `dir`; "" on success, else the system's reason.
std::string probe_write(const fs::path& dir) {
  const std::string probe = (dir / (".pbxshock_write_probe_" + std::to_string(getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) return std::strerror(errno);
  std::string why;
  const char byte = 0;
  if (::write(fd, &byte, 1) != 1) why = std::strerror(errno);
  if (::close(fd) != 0 && why.empty()) why = std::strerror(errno);
  ::unlink(probe.c_str());
  return why;
}

}  // namespace

std::string output_directory_problem(const std::string& dir) {
  const fs::path path(dir);
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) return "exists and is not a directory";
    const std::string why = probe_write(path);
    return why.empty() ? "" : "is not writable: " + why;
  }
  // Missing: find the nearest existing ancestor, which must be a directory.
  std::vector<fs::path> missing;
  fs::path p = path;
  while (!p.empty() && !fs::exists(fs::status(p, ec))) {
    missing.push_back(p);
    p = p.parent_path();
  }
  if (!p.empty() && !fs::is_directory(fs::status(p, ec)))
    return "cannot be created: " + quoted(p) + " is not a directory";
  fs::create_directories(path, ec);
  std::string why;
  if (ec) why = "cannot be created: " + ec.message();
  else if (const std::string w = probe_write(path); !w.empty()) why = "is not writable: " + w;
  // Leave no trace: a rejected deck makes no output, and the run creates the directory itself.
  for (const auto& m : missing) fs::remove(m, ec);  // deepest first; each is empty
  return why;
}

void create_output_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RunError("cannot create the output directory \"" + dir + "\": " + ec.message());
  if (!fs::is_directory(dir, ec)) throw RunError("the output directory \"" + dir + "\" is not a directory");
}

}  // namespace pbxshock
