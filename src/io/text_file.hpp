// Writing a small text file (deck_defaulted.xml) with every failure reported.
#pragma once
#include <string>

namespace pbxshock {

// Writes `text` to `path` (replacing it); throws RunError "cannot write PATH: <reason>".
void write_text_file(const std::string& path, const std::string& text);

}  // namespace pbxshock
