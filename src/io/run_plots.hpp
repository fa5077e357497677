// The PNG plots of a finished run (Output/plots): scripts/plot_run.py on the run directory,
// which maps the listed fields of every dump with the interfaces drawn, and plots F(t) and
// every probe's space-time diagram.
#pragma once
#include <iosfwd>
#include <string>

namespace pbxshock {

// Rank 0 only. The results are on disk already: a missing Python or matplotlib, or a failed
// plot, is one warning line on `log`, never a failed run. Returns whether the plots were made.
bool plot_run(const std::string& directory, const std::string& maps, std::ostream& log);

}  // namespace pbxshock
