// Deck interface of the initial conditions: the kind, and one sublist of constants per kind.
#include "run/initial_condition_parameters.hpp"

#include "core/error.hpp"

namespace pbxshock {

namespace {
void add_state(ListSpec& s, const std::string& prefix, const std::string& where, double rho, double p,
               bool transverse_velocities) {
  s.real(prefix + "density", rho, "kg/m^3", "Density " + where + ".", 0, 1e30, true);
  if (transverse_velocities) {
    s.real(prefix + "velocity_x", 0, "m/s", "x velocity " + where + ".")
        .real(prefix + "velocity_y", 0, "m/s", "y velocity " + where + ".")
        .real(prefix + "velocity_z", 0, "m/s", "z velocity " + where + ".");
  } else {
    s.real(prefix + "velocity", 0, "m/s", "Velocity along the tube " + where + ".");
  }
  s.real(prefix + "pressure", p, "Pa", "Pressure " + where + ".");
}

const Real pure_species[tarver_species] = {1, 0, 0, 0};

FlowState read_state(const Teuchos::ParameterList& p, const std::string& path, const std::string& prefix,
                     const MaterialModel& mat, int normal = -1) {
  const EosParams& eos = mat.eos;
  FlowState s;
  s.rho = p.get<double>(prefix + "density");
  s.p = p.get<double>(prefix + "pressure");
  if (normal >= 0) {
    s.u[normal] = p.get<double>(prefix + "velocity");
  } else {
    s.u[0] = p.get<double>(prefix + "velocity_x");
    s.u[1] = p.get<double>(prefix + "velocity_y");
    s.u[2] = p.get<double>(prefix + "velocity_z");
  }
  if (p.isParameter(prefix + "temperature")) s.T = p.get<double>(prefix + "temperature");
  const bool gas = eos.kind == EosKind::ideal_gas || eos.kind == EosKind::stiffened_gas;
  if (gas && s.T <= 0 && !(s.p + eos.p_inf > 0))
    throw InputError(path + "/" + prefix + "pressure: " + number_text(s.p) +
                     " Pa is not admissible; the EOS needs pressure + p_inf > 0");
  // The state must have a real sound speed (a solid in deep tension, a gas below zero).
  const double e = s.T > 0 ? eos_cold_energy(eos, s.rho) + thermal_energy(mat.thermal, pure_species, s.T)
                           : eos_internal_energy(eos, s.rho, s.p);
  if (!(eos_sound_speed_sq(eos, s.rho, e) > 0))
    throw InputError(path + "/" + prefix + (s.T > 0 ? "temperature" : "pressure") +
                     ": the state (density " + number_text(s.rho) + " kg/m^3) has no real sound speed in this EOS");
  return s;
}

const char* quadrant_names[4] = {"NE", "NW", "SW", "SE"};

// The axis of a planar initial condition (shock tube, layers), which the mesh must have.
int read_direction(const Teuchos::ParameterList& p, const std::string& path, int dim) {
  const auto dir = p.get<std::string>("direction");
  const int d = dir == "x" ? 0 : dir == "y" ? 1 : 2;
  if (d >= dim)
    throw InputError(path + "/direction: \"" + dir + "\" is not a direction of a " + std::to_string(dim) + "D mesh");
  return d;
}
}  // namespace

ListSpec initial_condition_parameters() {
  ListSpec s;
  s.name = "Initial Condition";
  s.doc = "The state at t = 0; only the sublist of the chosen `type` is read.";
  s.choice("type", "uniform", {"uniform", "shock_tube", "layers", "quadrants", "blast", "isentropic_vortex"},
           "Kind of initial condition.");
  ListSpec uniform;
  uniform.name = "Uniform";
  uniform.doc = "A uniform state.";
  add_state(uniform, "", "everywhere", 1, 1e5, true);
  uniform.real("temperature", 0, "K", "When positive, the state is set by density and temperature (the pressure is ignored): "
               "e = e_cold(rho) + e_th(T) of the pure material.", 0);
  ListSpec tube;
  tube.name = "Shock Tube";
  tube.doc = "A planar Riemann problem: two uniform states separated at `position` along `direction`.";
  tube.choice("direction", "x", {"x", "y", "z"}, "Axis normal to the initial discontinuity.")
      .real("position", 0.5, "m", "Position of the discontinuity along `direction`.");
  add_state(tube, "low_", "on the low-coordinate side", 1, 1, false);
  add_state(tube, "high_", "on the high-coordinate side", 0.125, 0.1, false);
  ListSpec layers;
  layers.name = "Layers";
  layers.doc = "Two to four planar layers of uniform state along `direction` (Woodward & Colella's interacting "
               "blast waves): layer 1 below `bound_1`, layer 2 up to `bound_2`, and so on.";
  layers.choice("direction", "x", {"x", "y", "z"}, "Axis normal to the layers.")
      .integer("count", 3, "Number of layers.", 2, 4)
      .real("bound_1", 0.1, "m", "Upper bound of layer 1.")
      .real("bound_2", 0.9, "m", "Upper bound of layer 2 (used with 3 or more layers).")
      .real("bound_3", 1.0, "m", "Upper bound of layer 3 (used with 4 layers).");
  const double wc_pressure[4] = {1000, 0.01, 100, 0.01};
  for (int n = 0; n < 4; ++n)
    add_state(layers, "layer" + std::to_string(n + 1) + "_", "in layer " + std::to_string(n + 1), 1, wc_pressure[n], false);
  ListSpec blast;
  blast.name = "Blast";
  blast.doc = "An ambient state with a round (spherical in 3D) region of another state: a Sedov blast when "
              "the region is small and its pressure high.";
  blast.real("x_center", 0, "m", "Centre of the region, x.")
      .real("y_center", 0, "m", "Centre, y.")
      .real("z_center", 0, "m", "Centre, z.")
      .real("radius", 0.01, "m", "Radius of the region: cells whose centre lies within it take the inner state.", 0, 1e30, true);
  add_state(blast, "ambient_", "outside the region", 1, 1e-6, true);
  add_state(blast, "inner_", "inside the region", 1, 1, true);
  ListSpec quad;
  quad.name = "Quadrants";
  quad.doc = "Four uniform states meeting at (x_split, y_split): the 2D Riemann problems of Lax & Liu (1998).";
  quad.real("x_split", 0.5, "m", "x of the corner where the quadrants meet.").real("y_split", 0.5, "m", "y of the corner.");
  for (const char* q : quadrant_names) add_state(quad, std::string(q) + "_", std::string("in the ") + q + " quadrant", 1, 1, true);
  ListSpec vortex;
  vortex.name = "Isentropic Vortex";
  vortex.doc = "The isentropic vortex of Yee et al. (1999) in nondimensional units: ambient density, pressure "
               "and temperature 1, carried by a uniform velocity. Use the ideal gas with the same gamma.";
  vortex.real("strength", 5, "", "Vortex strength beta.", 0)
      .real("x_center", 5, "m", "Initial centre, x.")
      .real("y_center", 5, "m", "Initial centre, y.")
      .real("velocity_x", 1, "m/s", "Ambient x velocity.")
      .real("velocity_y", 1, "m/s", "Ambient y velocity.");
  s.sublist(uniform).sublist(tube).sublist(layers).sublist(quad).sublist(blast).sublist(vortex);
  return s;
}

InitialCondition read_initial_condition(const Teuchos::ParameterList& p, const MaterialModel& eos, int dim,
                                        const std::string& path) {
  InitialCondition ic;
  const auto type = p.get<std::string>("type");
  const std::string base = path + "/";
  ic.gamma = eos.eos.gamma;
  if (type == "uniform") {
    ic.kind = InitialKind::uniform;
    ic.state[0] = read_state(p.sublist("Uniform"), base + "Uniform", "", eos);
  } else if (type == "shock_tube") {
    ic.kind = InitialKind::shock_tube;
    const auto& t = p.sublist("Shock Tube");
    ic.direction = read_direction(t, base + "Shock Tube", dim);
    ic.split[ic.direction] = t.get<double>("position");
    ic.state[0] = read_state(t, base + "Shock Tube", "low_", eos, ic.direction);
    ic.state[1] = read_state(t, base + "Shock Tube", "high_", eos, ic.direction);
  } else if (type == "layers") {
    ic.kind = InitialKind::layers;
    const auto& t = p.sublist("Layers");
    ic.direction = read_direction(t, base + "Layers", dim);
    ic.n_layers = t.get<int>("count");
    for (int n = 0; n + 1 < ic.n_layers; ++n) {
      const std::string name = "bound_" + std::to_string(n + 1);
      ic.layer_bounds[n] = t.get<double>(name);
      if (n > 0 && !(ic.layer_bounds[n] > ic.layer_bounds[n - 1]))
        throw InputError(base + "Layers/" + name + ": " + number_text(ic.layer_bounds[n]) + " m must exceed bound_" +
                         std::to_string(n) + " (" + number_text(ic.layer_bounds[n - 1]) + " m)");
    }
    for (int n = 0; n < ic.n_layers; ++n)
      ic.state[n] = read_state(t, base + "Layers", "layer" + std::to_string(n + 1) + "_", eos, ic.direction);
  } else if (type == "blast") {
    ic.kind = InitialKind::blast;
    ic.dim = dim;
    const auto& b = p.sublist("Blast");
    ic.split[0] = b.get<double>("x_center");
    ic.split[1] = b.get<double>("y_center");
    ic.split[2] = b.get<double>("z_center");
    ic.blast_radius = b.get<double>("radius");
    ic.state[0] = read_state(b, base + "Blast", "ambient_", eos);
    ic.state[1] = read_state(b, base + "Blast", "inner_", eos);
  } else if (type == "quadrants") {
    if (dim < 2) throw InputError(base + "type: \"quadrants\" needs Mesh/dimensions >= 2");
    ic.kind = InitialKind::quadrants;
    const auto& q = p.sublist("Quadrants");
    ic.split[0] = q.get<double>("x_split");
    ic.split[1] = q.get<double>("y_split");
    for (int n = 0; n < 4; ++n) ic.state[n] = read_state(q, base + "Quadrants", std::string(quadrant_names[n]) + "_", eos);
  } else {
    if (dim != 2) throw InputError(base + "type: \"isentropic_vortex\" needs Mesh/dimensions = 2");
    if (eos.eos.kind != EosKind::ideal_gas) throw InputError(base + "type: \"isentropic_vortex\" needs Material/eos = ideal_gas");
    ic.kind = InitialKind::isentropic_vortex;
    const auto& v = p.sublist("Isentropic Vortex");
    ic.vortex_strength = v.get<double>("strength");
    ic.vortex_center[0] = v.get<double>("x_center");
    ic.vortex_center[1] = v.get<double>("y_center");
    ic.state[0].u[0] = v.get<double>("velocity_x");
    ic.state[0].u[1] = v.get<double>("velocity_y");
  }
  return ic;
}

}  // namespace pbxshock
