// The rule for names a user gives to deck items (shapes, materials, probes, interfaces): they
// become file names, HDF5 dataset names and CSV column headers, so only letters, digits, '_'
// and '-' are allowed. And the one way a deck string lists such names.
#pragma once
#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace pbxshock {

// Throws InputError "<path>: a <what> name may hold only letters, digits, '_' and '-'".
inline void check_user_name(const std::string& name, const std::string& path, const std::string& what) {
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      throw InputError(path + ": a " + what + " name may hold only letters, digits, '_' and '-'");
}

// A list of names in one deck string, "a, b, c" or "a b c" (names hold no spaces or commas).
inline std::vector<std::string> name_list(const std::string& text) {
  std::string t = text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace pbxshock
