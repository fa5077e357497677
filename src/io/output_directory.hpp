// The output directory: checked before a run (it exists as a directory or can be created, and
// a file can be written in it), created when the first output is written.
#pragma once
#include <string>

namespace pbxshock {

// "" when `dir` can serve as the output directory, else why not, as a phrase that follows the
// quoted name ("exists and is not a directory"). Leaves nothing behind: directories it had
// to create for the probe, and the probe file, are removed again.
std::string output_directory_problem(const std::string& dir);

// Creates `dir` and its parents if missing; throws RunError naming what failed.
void create_output_directory(const std::string& dir);

}  // namespace pbxshock
