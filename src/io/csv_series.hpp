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
  // and the rows whose step is <= restart_step.
  CsvSeries(const std::string& path, const std::string& header, long restart_step, bool writer);
  std::ofstream& row() { return out_; }
  void flush() { if (writer_) out_.flush(); }
  bool writer() const { return writer_; }

 private:
  bool writer_;
  std::ofstream out_;
};

}  // namespace pbxshock
