// CSV series with restart-safe truncation.
#include "io/csv_series.hpp"

#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace pbxshock {

CsvSeries::CsvSeries(const std::string& path, const std::string& header, long restart_step, bool writer)
    : writer_(writer) {
  if (!writer_) return;
  std::vector<std::string> keep;
  if (restart_step >= 0) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
      if (std::stol(line.substr(0, line.find(','))) <= restart_step) keep.push_back(line);
    }
  }
  out_.open(path, std::ios::trunc);
  if (!out_) throw RunError("cannot write " + path);
  out_ << header << "\n";
  for (const auto& l : keep) out_ << l << "\n";
  out_.precision(17);
}

}  // namespace pbxshock
