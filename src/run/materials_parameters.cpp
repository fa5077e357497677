// The `Materials` and `Interfaces` lists: declarations (reusing the single-material and
// initial-condition declarations, so a material of several reads exactly like `Material`) and
// readers with the cross-checks between them and `Geometry`.
#include "run/materials_parameters.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "input/user_names.hpp"
#include "run/initial_condition_parameters.hpp"
#include "solver/material_parameters.hpp"

namespace pbxshock {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

const InterfaceSpec& InterfaceTable::between(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  for (const auto& p : pairs)
    if (p.a == lo && p.b == hi) return p;
  throw std::logic_error("InterfaceTable: no pair " + std::to_string(lo) + ", " + std::to_string(hi));
}

ListSpec materials_parameters() {
  auto item = std::make_shared<ListSpec>(material_parameters());
  item->name = "<material name>";
  item->doc = "One material, named by the user: the same composition as Material (EOS, thermal, strength, "
              "chemistry and their sublists), the shape it fills at t = 0 and its own initial condition.";
  item->text("region", "", "The Geometry shape the material fills at t = 0: its levelset is the shape's signed "
                           "distance, positive inside. Required.");
  item->sublist(initial_condition_parameters());
  ListSpec s;
  s.name = "Materials";
  s.doc = "Several materials on one mesh, each named by the user (give either this or Material), coupled by the "
          "ghost-fluid method (docs/numerics.md). Where two regions overlap, the material listed first keeps the "
          "overlap; where no region is, is void. At most 4 materials; 2D only; the cells must be square and "
          "patches at least 6 cells wide (the method uses 6 ghost layers). Each pair of materials meets as the "
          "Interfaces table says (bonded, debonding under tension, or unbonded; contact where surfaces touch "
          "again); every material-void surface is free.";
  s.item = item;
  return s;
}

ListSpec interfaces_parameters() {
  auto item = std::make_shared<ListSpec>();
  item->name = "<interface name>";
  item->doc = "One pair of materials, named by the user. Pairs not listed are bonded with no cohesion.";
  item->text("materials", "", "The two material names, \"a, b\" (or \"a b\"). Required.")
      .choice("bond", "bonded", {"bonded", "unbonded"},
              "bonded: the materials stick until the interfacial normal tension exceeds cohesive_strength, then the "
              "point debonds for good; unbonded: never bonded (free surfaces in contact when they touch).")
      .real("cohesive_strength", 0, "Pa", "Tensile strength of a bonded interface (0: no cohesion, debonds under "
                                           "any tension).", 0);
  ListSpec s;
  s.name = "Interfaces";
  s.doc = "How each pair of the Materials meets: bonded with a cohesive strength, or never bonded.";
  s.item = item;
  return s;
}

ListSpec levelset_parameters() {
  ListSpec s;
  s.name = "Levelsets";
  s.doc = "Transport and reinitialization of the materials' levelsets (used with Materials only; docs/numerics.md).";
  s.real("band_cells", 8, "cells",
         "Half-width of the narrow band the levelsets are computed in; beyond it they are held at +-band. It must "
         "reach past the ghost band (3.5 cells) and its probes (1.5 cells). On a refined mesh these are cells of the "
         "finest level, and every patch the band reaches is kept there (Refinement).",
         5.5, 100)
      .integer("reinit_interval", 5,
               "At most this many steps between reinitializations to a signed distance (0: no schedule). The run "
               "also reinitializes whenever the interfaces may have moved half a cell since the last one, whatever "
               "this is (docs/numerics.md, \"Reinitialization on travel\").",
               0, 1000000)
      .integer("reinit_iterations", 10, "Pseudo-time steps (TVD-RK3) of one reinitialization.", 1, 1000)
      .real("reinit_cfl", 0.3, "", "Pseudo-time step of the reinitialization over the cell size.", 0.01, 0.5)
      .real("contact_gap_cells", 0.5, "cells",
            "Two materials' surfaces closer than this touch: an unbonded or debonded pair is a contact there while "
            "it pushes, and a gap this narrow between surfaces that approach (or between bonded ones) is closed. "
            "Wider gaps are void.",
            0.01, 1.5)
      .flag("skip_far_patches", true,
            "Update each material only on the patches its levelset reaches (its cells, its ghost band and two "
            "cells): the others hold its far state, which an update would not change; and reinitialize the "
            "levelsets only on patches where one is inside its band. false updates everything everywhere, with the "
            "same results bit for bit (for checking and timing).");
  return s;
}

LevelsetControl read_levelset_control(const Teuchos::ParameterList& p) {
  LevelsetControl c;
  c.band_cells = p.get<double>("band_cells");
  c.reinit_interval = p.get<int>("reinit_interval");
  c.reinit_iterations = p.get<int>("reinit_iterations");
  c.reinit_cfl = p.get<double>("reinit_cfl");
  c.contact_gap_cells = p.get<double>("contact_gap_cells");
  c.skip_far_patches = p.get<bool>("skip_far_patches");
  return c;
}

std::vector<MaterialSetup> read_materials(const Teuchos::ParameterList& materials, const ShapeSet& geometry, int dim,
                                          double end_time) {
  std::vector<std::string> shapes;
  for (const auto& s : geometry.shapes()) shapes.push_back(s.name);
  std::vector<MaterialSetup> out;
  for (auto it = materials.begin(); it != materials.end(); ++it) {
    MaterialSetup m;
    m.name = materials.name(it);
    const std::string path = "Materials/" + m.name;
    check_user_name(m.name, path, "material");
    const auto& p = materials.sublist(m.name);
    m.region = p.get<std::string>("region");
    if (m.region.empty())
      throw InputError(path + "/region: required: the Geometry shape the material fills" +
                       (shapes.empty() ? std::string(" (the deck has no Geometry)") : " (shapes: " + joined(shapes) + ")"));
    if (!geometry.has(m.region))
      throw InputError(path + "/region: \"" + m.region + "\" is not a Geometry shape" +
                       (shapes.empty() ? std::string(" (the deck has no Geometry)") : " (shapes: " + joined(shapes) + ")"));
    m.model = read_material(p, dim, end_time, &m.summary, path);
    m.initial = read_initial_condition(p.sublist("Initial Condition"), m.model, dim, path + "/Initial Condition");
    out.push_back(std::move(m));
  }
  return out;
}

InterfaceTable read_interfaces(const Teuchos::ParameterList& interfaces, const std::vector<MaterialSetup>& materials) {
  InterfaceTable t;
  const int n = int(materials.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) t.pairs.push_back({a, b, BondKind::bonded, 0.0});
  std::vector<std::string> names;
  for (const auto& m : materials) names.push_back(m.name);
  std::vector<std::string> given_by(t.pairs.size());
  for (auto it = interfaces.begin(); it != interfaces.end(); ++it) {
    const std::string name = interfaces.name(it);
    const std::string path = "Interfaces/" + name;
    check_user_name(name, path, "interface");
    const auto& p = interfaces.sublist(name);
    const auto pair = name_list(p.get<std::string>("materials"));
    if (pair.size() != 2)
      throw InputError(path + "/materials: \"" + p.get<std::string>("materials") +
                       "\" must name two materials, \"a, b\" (materials: " + joined(names) + ")");
    int index[2];
    for (int k = 0; k < 2; ++k) {
      const auto f = std::find(names.begin(), names.end(), pair[k]);
      if (f == names.end())
        throw InputError(path + "/materials: \"" + pair[k] + "\" is not one of the Materials (" + joined(names) + ")");
      index[k] = int(f - names.begin());
    }
    if (index[0] == index[1]) throw InputError(path + "/materials: a material cannot meet itself (\"" + pair[0] + "\" twice)");
    const int lo = std::min(index[0], index[1]), hi = std::max(index[0], index[1]);
    for (size_t k = 0; k < t.pairs.size(); ++k) {
      InterfaceSpec& s = t.pairs[k];
      if (s.a != lo || s.b != hi) continue;
      if (!given_by[k].empty())
        throw InputError(path + "/materials: the pair " + pair[0] + ", " + pair[1] + " is already given by Interfaces/" +
                         given_by[k]);
      given_by[k] = name;
      s.bond = p.get<std::string>("bond") == "unbonded" ? BondKind::unbonded : BondKind::bonded;
      s.cohesive_strength = p.get<double>("cohesive_strength");
      if (s.bond == BondKind::unbonded && s.cohesive_strength != 0)
        throw InputError(path + "/cohesive_strength: " + number_text(s.cohesive_strength) +
                         " Pa given for an unbonded pair (only a bonded interface has a strength)");
    }
  }
  return t;
}

}  // namespace pbxshock
