// Error types. InputError is a problem with the user's deck or command line (exit code 2);
// RunError is a run that cannot go on (a bad state, an I/O failure; exit code 3).
#pragma once
#include <stdexcept>
#include <string>

namespace pbxshock {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A RunError that every rank throws with the same message (a collective check failed), so the
// run can end cleanly with one message instead of an MPI_Abort race.
struct CollectiveRunError : RunError {
  using RunError::RunError;
};

constexpr int exit_input_error = 2;
constexpr int exit_run_error = 3;

}  // namespace pbxshock
