// Deck interface of the time loop: what the Time sublist holds (TimeControl), its declaration
// and its reader.
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"

namespace pbxshock {

struct TimeControl {
  double end_time = 0.2;   // s
  long max_steps = 1000000;
  double cfl = 0.5;
  double max_dt = 0;            // s; 0: no limit beyond the stability limits
  double max_wall_seconds = 0;  // 0: no limit
};

ListSpec time_parameters();
TimeControl read_time(const Teuchos::ParameterList& p);

}  // namespace pbxshock
