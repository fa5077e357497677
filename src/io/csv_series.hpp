// A CSV time series written by rank 0 (history.csv, probe files). Each row starts with the
// step number; on restart the file is cut back to the checkpoint's step and then appended,
// so a restarted run neither loses nor duplicates rows.
#pragma once
#include <fstream>
#include <string>

namespace pbxshock {

class CsvSeries {
 public:
  // Fresh start (restart_step < 0): truncate and write the header. Restart: keep the header
  // and the complete rows whose step is <= restart_step (a row cut short by a crash or a
  // failed write is dropped); the cut-back file replaces the old one by a rename, so a crash
  // during the restart itself loses nothing either.
  CsvSeries(const std::string& path, const std::string& header, long restart_step, bool writer);
  // The stream for the next row (clears errno, so flush() can say why a write failed).
  std::ofstream& row();
  // Writes the rows out; throws RunError ("cannot write PATH: File too large") when the
  // stream failed, on this row or any before it.
  void flush();
  bool writer() const { return writer_; }

 private:
  bool writer_;
  std::string path_;
  std::ofstream out_;
};

}  // namespace pbxshock
