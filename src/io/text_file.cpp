// The stream is closed before its state is checked: the data reach the file at close, so a
// full disk or a file-size limit shows only then.
#include "io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.hpp"

namespace pbxshock {

void write_text_file(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::trunc);
  if (out) {
    errno = 0;
    out << text;
    out.close();
  }
  if (!out) throw RunError("cannot write " + path + ": " + (errno ? std::strerror(errno) : "write error"));
}

}  // namespace pbxshock
