// Runs the plotting script as a child process (matplotlib does the drawing; the solver links
// no plotting library).
#include "io/run_plots.hpp"

#include <cstdlib>
#include <ostream>

namespace pbxshock {

namespace {
// The argument in single quotes for /bin/sh ('\'' for a quote inside).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

bool plot_run(const std::string& directory, const std::string& maps, std::ostream& log) {
  const std::string script = std::string(PBX_SCRIPTS_DIR) + "/plot_run.py";
  const std::string command = "/usr/bin/python3 " + quoted(script) + " " + quoted(directory) + " --maps " + quoted(maps) +
                              " > " + quoted(directory + "/plots.log") + " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    log << "pbxshock: warning: the plots were not made (" << script << " failed; see " << directory
        << "/plots.log); the results are complete" << std::endl;
    return false;
  }
  log << "pbxshock: plots (PNG) in " << directory << "/, listed in plots.log" << std::endl;
  return true;
}

}  // namespace pbxshock
