// Failed writes become one RunError naming the file and the reason, in process: the CSV
// series and the text writer under a file-size limit, the reasons io_failure finds when a
// call gives none, and the restart cut-back of a series that a crash left mid-row. (Failed
// HDF5 writes are tested through the executable, unit_tests/scripts/io_file_size_limit.sh:
// after one, HDF5 cannot shut down and the process ends at MPI_Finalize.)
#include <gtest/gtest.h>
#include <mpi.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_series.hpp"
#include "io/io_failure.hpp"
#include "io/text_file.hpp"
#include "test_paths.hpp"

using testing_helpers::test_output_path;
namespace fs = std::filesystem;

namespace {

// A file-size limit (ulimit -f) for the life of the guard; SIGXFSZ is ignored meanwhile, as
// the driver ignores it, so writes beyond the limit fail with EFBIG instead of killing us.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit l = saved_;
    l.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &l);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_;
  void (*old_handler_)(int);
};

bool is_root() {
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(IoFailure, CsvSeriesNamesTheFileAndTheReason) {
  if (!is_root()) return;
  const std::string path = test_output_path("io_failure_series.csv");
  std::string message;
  {
    FileSizeLimit limit(4096);
    pbxshock::CsvSeries csv(path, "step,value", -1, true);
    try {
      for (int n = 0; n < 10000; ++n) {
        csv.row() << n << "," << 0.125 * n << "\n";
        csv.flush();
      }
    } catch (const pbxshock::RunError& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, "cannot write " + path + ": File too large");
  EXPECT_LE(fs::file_size(path), 4096u);
}

TEST(IoFailure, TextFileNamesTheFileAndTheReason) {
  if (!is_root()) return;
  const std::string path = test_output_path("io_failure_text.xml");
  std::string message;
  {
    FileSizeLimit limit(1000);
    try {
      pbxshock::write_text_file(path, std::string(5000, 'x'));
    } catch (const pbxshock::RunError& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, "cannot write " + path + ": File too large");
  EXPECT_NO_THROW(pbxshock::write_text_file(path, "fits"));
  EXPECT_EQ(text_of(path), "fits");
  const std::string nowhere = test_output_path("io_failure_gone") + "/deck.xml";
  fs::remove_all(fs::path(nowhere).parent_path());
  try {
    pbxshock::write_text_file(nowhere, "x");
    ADD_FAILURE() << "no error for a missing directory";
  } catch (const pbxshock::RunError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + nowhere + ": No such file or directory");
  }
}

// The reasons found without errno (what MPI-IO leaves HDF5 with).
TEST(IoFailure, ReasonsWithoutErrno) {
  if (!is_root()) return;
  const std::string dir = test_output_path("io_failure_reasons");
  fs::create_directories(dir);
  EXPECT_EQ(pbxshock::write_failure_reason(dir + "/f.h5", 1e6), "");  // nothing wrong here
  {
    FileSizeLimit limit(200 * 1024);
    EXPECT_EQ(pbxshock::write_failure_reason(dir + "/f.h5", 1e6),
              "File too large (the file-size limit, ulimit -f, is 204800 bytes)");
  }
  EXPECT_EQ(pbxshock::write_failure_reason(dir + "/gone/f.h5", 1e6),
            "No such file or directory (the directory " + dir + "/gone is gone)");
  EXPECT_EQ(pbxshock::write_failure_reason(dir + "/f.h5", 1e30).rfind("No space left on device (", 0), 0u);
}

// A crash mid-row leaves a partial last line; the restart keeps only complete rows up to the
// checkpoint's step, and replaces the file whole (a crash during the cut-back loses nothing).
TEST(IoFailure, RestartDropsRowsCutShort) {
  if (!is_root()) return;
  const std::string path = test_output_path("io_failure_restart.csv");
  std::ofstream(path) << "step,a,b\n0,1,2\n1,1,2\n2,1\n3,1,2\n4,1,2\nx,1,2\n5,1,2\n6,1,2\n7,1";
  {
    pbxshock::CsvSeries csv(path, "step,a,b", 6, true);
    csv.row() << 7 << ",3,4\n";
    csv.flush();
  }
  EXPECT_EQ(text_of(path), "step,a,b\n0,1,2\n1,1,2\n3,1,2\n4,1,2\n5,1,2\n6,1,2\n7,3,4\n");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  {
    pbxshock::CsvSeries csv(path, "step,a,b", 3, true);
  }
  EXPECT_EQ(text_of(path), "step,a,b\n0,1,2\n1,1,2\n3,1,2\n");
}
