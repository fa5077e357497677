// CSV series with restart-safe truncation and checked writes.
#include "io/csv_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/error.hpp"

namespace pbxshock {

namespace {

std::string system_error() { return errno != 0 ? std::strerror(errno) : "write error"; }

// The rows of an existing series worth keeping on restart: complete (newline-terminated, as
// many columns as the header), numbered, and not beyond the checkpoint's step.
std::vector<std::string> rows_to_keep(const std::string& path, const std::string& header, long restart_step) {
  std::vector<std::string> keep;
  std::ifstream in(path);
  const auto columns = std::count(header.begin(), header.end(), ',');
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // the last line had no newline: cut short mid-write
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    const std::string step = line.substr(0, line.find(','));
    if (step.empty() || step.size() > 18 || step.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::count(line.begin(), line.end(), ',') != columns) continue;
    if (std::stol(step) <= restart_step) keep.push_back(line);
  }
  return keep;
}

}  // namespace

CsvSeries::CsvSeries(const std::string& path, const std::string& header, long restart_step, bool writer)
    : writer_(writer), path_(path) {
  if (!writer_) return;
  if (restart_step >= 0) {
    const auto keep = rows_to_keep(path, header, restart_step);
    const std::string tmp = path + ".partial";
    {
      errno = 0;
      std::ofstream cut(tmp, std::ios::trunc);
      cut.precision(17);
      cut << header << "\n";
      for (const auto& l : keep) cut << l << "\n";
      cut.close();
      if (!cut) throw RunError("cannot write " + tmp + ": " + system_error());
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw RunError("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
    errno = 0;
    out_.open(path, std::ios::app);
    if (!out_) throw RunError("cannot write " + path + ": " + system_error());
  } else {
    errno = 0;
    out_.open(path, std::ios::trunc);
    if (!out_) throw RunError("cannot write " + path + ": " + system_error());
    out_ << header << "\n";
  }
  out_.precision(17);
  flush();
}

std::ofstream& CsvSeries::row() {
  errno = 0;
  return out_;
}

void CsvSeries::flush() {
  if (!writer_) return;
  out_.flush();
  if (!out_) throw RunError("cannot write " + path_ + ": " + system_error());
}

}  // namespace pbxshock
