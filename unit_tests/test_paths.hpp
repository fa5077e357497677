// Where tests write: every file or directory a test creates goes through test_output_path(),
// which puts it under PBX_TEST_OUTPUT_ROOT, a folder of the build tree set by
// unit_tests/CMakeLists.txt. Paths are absolute, so the working directory of ctest or of a
// hand-run test binary does not matter and nothing can land in the source tree.
#pragma once
#include <mpi.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace testing_helpers {

// Absolute path of `name` (a file or directory, possibly "dir/file") under the test output
// root; the root and the folders above `name` are created on demand, `name` itself is not.
// Runs on several ranks get a folder of their own ("ranks_2/..."), so that ctest -j can run a
// test and its MPI twin (mpi2.physics_tests) at the same time without sharing files.
inline std::string test_output_path(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path root(PBX_TEST_OUTPUT_ROOT);
  int initialized = 0, ranks = 1;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks > 1) root /= "ranks_" + std::to_string(ranks);
  const fs::path path = root / name;
  std::error_code ignored;  // ranks race to create the same folders; the loser sees EEXIST
  fs::create_directories(path.parent_path(), ignored);
  return path.string();
}

}  // namespace testing_helpers
