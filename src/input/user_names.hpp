// The rule for names a user gives to deck items (shapes, materials, probes, interfaces): they
// become file names, HDF5 dataset names and CSV column headers, so only letters, digits, '_'
// and '-' are allowed.
#pragma once
#include <cctype>
#include <string>

#include "core/error.hpp"

namespace pbxshock {

// Throws InputError "<path>: a <what> name may hold only letters, digits, '_' and '-'".
inline void check_user_name(const std::string& name, const std::string& path, const std::string& what) {
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      throw InputError(path + ": a " + what + " name may hold only letters, digits, '_' and '-'");
}

}  // namespace pbxshock
