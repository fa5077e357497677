// Deck interface of the time loop: end time, step limit, CFL number, wall-clock limit.
#include "run/time_parameters.hpp"

namespace pbxshock {

ListSpec time_parameters() {
  ListSpec s;
  s.name = "Time";
  s.doc = "Length of the run and the time-step control.";
  s.real("end_time", 0.2, "s", "Simulated time at which the run stops.", 0, 1e3, true)
      .integer("max_steps", 1000000, "Largest number of time steps; the run stops there (with a final checkpoint).", 1, 2000000000)
      .real("cfl", 0.5, "", "CFL number: dt = cfl / max over cells of sum_d (|u_d| + c) / dx_d.", 0, 1, true)
      .real("max_dt", 0, "s", "Largest time step, below the stability limits (0: none); resolves slow processes "
            "such as an adiabatic explosion in a still material.", 0)
      .real("max_wall_seconds", 0, "s", "Wall-clock limit; the run checkpoints and stops when it is reached (0: none).", 0);
  return s;
}

TimeControl read_time(const Teuchos::ParameterList& p) {
  TimeControl t;
  t.end_time = p.get<double>("end_time");
  t.max_steps = p.get<int>("max_steps");
  t.cfl = p.get<double>("cfl");
  t.max_wall_seconds = p.get<double>("max_wall_seconds");
  t.max_dt = p.get<double>("max_dt");
  return t;
}

}  // namespace pbxshock
