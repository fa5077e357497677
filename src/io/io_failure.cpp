// The checks behind a write failure's message, and the MPI_COMM_SELF attribute whose delete
// callback ends the process before HDF5's own shutdown callback runs.
#include "io/io_failure.hpp"

#include <mpi.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"

namespace pbxshock {

namespace {

// The file's size: its data and room for HDF5's metadata (a few kB per dataset).
double file_bytes(double data) { return data + 64e3 + 0.05 * data; }

std::string bytes_text(double b) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.0f bytes", b);
  return buf;
}

int end_now(MPI_Comm, int, void*, void*) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(exit_run_error);
}

}  // namespace

std::string write_failure_reason(const std::string& path, double bytes) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string where = dir.empty() ? "." : dir;
  struct stat st;
  if (::stat(where.c_str(), &st) != 0) return "No such file or directory (the directory " + where + " is gone)";
  struct rlimit limit;
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      double(limit.rlim_cur) < file_bytes(bytes))
    return "File too large (the file-size limit, ulimit -f, is " + bytes_text(double(limit.rlim_cur)) + ")";
  struct statvfs fs;
  if (::statvfs(where.c_str(), &fs) == 0) {
    const double free = double(fs.f_bavail) * double(fs.f_frsize);
    if (free < file_bytes(bytes)) return "No space left on device (" + bytes_text(free) + " free)";
  }
  return "";
}

void end_process_before_hdf5_shutdown() {
  static bool registered = false;
  if (registered) return;
  registered = true;
  // Set after HDF5's own attribute (HDF5 sets it when the library starts, before any file is
  // written), so MPI_Finalize calls this first.
  int key;
  MPI_Comm_create_keyval(MPI_COMM_NULL_COPY_FN, end_now, &key, nullptr);
  MPI_Comm_set_attr(MPI_COMM_SELF, key, nullptr);
}

}  // namespace pbxshock
