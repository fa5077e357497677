// Deck interface of adaptive refinement (docs/refinement.md, "Refinement in a run").
#include "mesh/refinement_parameters.hpp"

#include "core/error.hpp"

namespace pbxshock {

ListSpec refinement_parameters() {
  ListSpec s;
  s.name = "Refinement";
  s.doc = "Adaptive refinement, used when Mesh/max_level > 0: every regrid_every steps each patch whose cells exceed "
          "a threshold (or that lies in the static box) is refined one level, up to max_level, together with the "
          "patches around it; a family of patches whose cells are all below coarsen_fraction of every threshold is "
          "coarsened one level. The initial state is refined the same way before the first step. With Materials, "
          "every patch where a levelset is inside its narrow band (Levelsets/band_cells) is always refined to "
          "max_level, with the patches around it: the ghost-fluid method couples the materials on the finest "
          "level only, and a run stops if an interface comes within the ghost band of a coarser patch.";
  s.integer("regrid_every", 5, "Steps between regrids. A front must not cross a patch's ghost layers between two "
            "regrids; at CFL 0.5 that is about 6 steps.", 1, 1000000)
      .real("density_jump", 0.1, "", "Relative density jump |rho_a - rho_b| / min(rho_a, rho_b) between neighbouring "
            "cells above which a patch is refined (shocks, contacts; 0: off).", 0)
      .real("pressure_jump", 0, "Pa", "Pressure difference between neighbouring cells of a patch above which it is "
            "refined (0: off). Unlike the density, the pressure is compared inside patches only.", 0)
      .real("temperature", 0, "K", "Temperature above which a patch is refined (hotspots, reaction fronts; 0: off).", 0)
      .real("temperature_reference", 298.15, "K", "The temperature criterion measures from here: a cell scores "
            "(T - temperature_reference) / (temperature - temperature_reference), so it refines above temperature "
            "and lets its patch coarsen below temperature_reference + coarsen_fraction x (temperature - "
            "temperature_reference). Set it to the unheated material's temperature. (Scored as T / temperature, "
            "a threshold below 4 x the ambient 298 K never let a patch coarsen.) Must be below temperature.", 0)
      .real("coarsen_fraction", 0.25, "", "A patch may be coarsened when every criterion is below this fraction of "
            "its threshold (hysteresis between refining and coarsening; for the temperature, of its excess over "
            "temperature_reference).", 0, 1, true, true)
      .integer("buffer_cells", 0, "Buffer around the cells above a threshold, in cells of their patch's level: a "
               "patch touching a refined one refines with it only if such a cell lies within buffer_cells of it. 0: "
               "every patch that touches it (a buffer of one whole patch). A front crosses at most cfl cells per "
               "step, so buffer_cells must be at least Time/cfl x regrid_every. The static box always keeps a "
               "buffer of one patch.", 0, 1000000);
  const char* axes[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const std::string a = axes[d];
    s.real("box_" + a + "_min", 0, "m", "Lower bound along " + a + " of a static region kept on the finest level "
           "(the box is off unless box_" + a + "_max > box_" + a + "_min along every axis the mesh uses).")
        .real("box_" + a + "_max", 0, "m", "Upper bound along " + a + " of the static region.");
  }
  return s;
}

RefinementSpec read_refinement(const Teuchos::ParameterList& p, const MeshSpec& mesh, bool interfaces_refine,
                               double cfl) {
  RefinementSpec r;
  r.regrid_every = p.get<int>("regrid_every");
  r.density_jump = p.get<double>("density_jump");
  r.pressure_jump = p.get<double>("pressure_jump");
  r.temperature = p.get<double>("temperature");
  r.temperature_reference = p.get<double>("temperature_reference");
  if (r.temperature > 0 && !(r.temperature_reference < r.temperature))
    throw InputError("Refinement/temperature_reference: " + number_text(r.temperature_reference) +
                     " K is not below Refinement/temperature " + number_text(r.temperature) +
                     " K; the criterion refines above temperature and measures from temperature_reference");
  r.coarsen_fraction = p.get<double>("coarsen_fraction");
  r.buffer_cells = p.get<int>("buffer_cells");
  if (r.buffer_cells > 0 && double(r.buffer_cells) < cfl * double(r.regrid_every))
    throw InputError("Refinement/buffer_cells: " + std::to_string(r.buffer_cells) + " cells is less than a front " +
                     "may cross between two regrids (Time/cfl " + number_text(cfl) + " x regrid_every " +
                     std::to_string(r.regrid_every) + "); raise it or regrid more often");
  const char* axes[3] = {"x", "y", "z"};
  bool any_box = false, whole_box = true;
  for (int d = 0; d < 3; ++d) {
    r.box_lo[d] = p.get<double>(std::string("box_") + axes[d] + "_min");
    r.box_hi[d] = p.get<double>(std::string("box_") + axes[d] + "_max");
    if (d >= mesh.dim) continue;
    any_box = any_box || r.box_hi[d] != r.box_lo[d];
    whole_box = whole_box && r.box_hi[d] > r.box_lo[d];
  }
  if (any_box && !whole_box)
    throw InputError("Refinement/box_x_min: the static box needs box_<axis>_max > box_<axis>_min along each of the " +
                     std::to_string(mesh.dim) + " axes the mesh uses");
  r.has_box = any_box;
  for (int d = 0; r.has_box && d < mesh.dim; ++d)
    if (r.box_hi[d] <= mesh.lo[d] || r.box_lo[d] >= mesh.hi[d])
      throw InputError(std::string("Refinement/box_") + axes[d] + "_min: the static box [" + number_text(r.box_lo[d]) +
                       ", " + number_text(r.box_hi[d]) + "] m lies outside the domain along " + axes[d]);
  if (mesh.max_level > 0 && !interfaces_refine && r.density_jump == 0 && r.pressure_jump == 0 && r.temperature == 0 &&
      !r.has_box)
    throw InputError("Refinement/density_jump: Mesh/max_level is " + std::to_string(mesh.max_level) +
                     " but every criterion is off and there is no static box, so nothing would ever refine");
  return r;
}

}  // namespace pbxshock
