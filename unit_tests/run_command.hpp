// Runs a shell command for the tests that drive the real executable, and returns its exit
// code with stdout and stderr together.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace testing_helpers {

struct CommandOutcome {
  int exit_code;  // -1 when the command did not exit normally (a signal)
  std::string output;
};

inline CommandOutcome run_command(const std::string& cmd) {
  CommandOutcome o{-1, ""};
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return o;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) o.output += buf.data();
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace testing_helpers
