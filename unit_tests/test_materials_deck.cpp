// Decks with several materials (issue 9, item 1): the Materials, Geometry and Interfaces
// lists are read into one setup per material (its composition, the shape it fills and its
// own initial condition) and a table of every material pair; each fault names its parameter.
// Runs of such decks: unit_tests/test_multi_material_run.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "deck_builder.hpp"
#include "run/run_config.hpp"
#include "run_command.hpp"
#include "test_paths.hpp"
#include "three_phase_deck.hpp"

using namespace pbxshock;

namespace {

// The message read_run_config throws for `deck` ("" if it reads).
std::string input_error(const testing_helpers::DeckBuilder& deck) {
  try {
    read_run_config(deck.list());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MaterialsDeck, ReadsEveryMaterialWithItsRegionStateAndInterfaces) {
  const RunConfig c = read_run_config(testing_helpers::three_phase_deck("materials_read").list());
  ASSERT_EQ(c.materials.size(), 3u);
  // Deck order is kept: it decides who keeps an overlap.
  EXPECT_EQ(c.materials[0].name, "hmx");
  EXPECT_EQ(c.materials[1].name, "estane");
  EXPECT_EQ(c.materials[2].name, "gas");
  EXPECT_EQ(c.materials[0].region, "crystal");
  EXPECT_EQ(c.materials[0].model.eos.kind, EosKind::birch_murnaghan);
  EXPECT_EQ(c.materials[0].model.strength.kind, StrengthKind::elastic_plastic);
  EXPECT_TRUE(c.materials[0].model.vars.has_species());
  EXPECT_EQ(c.materials[1].model.eos.kind, EosKind::us_up);
  EXPECT_EQ(c.materials[1].model.strength.kind, StrengthKind::maxwell);
  EXPECT_EQ(c.materials[2].model.eos.kind, EosKind::ideal_gas);
  EXPECT_DOUBLE_EQ(c.materials[0].initial.state[0].rho, 1900.0);
  EXPECT_DOUBLE_EQ(c.materials[1].initial.state[0].u[1], -500.0);
  EXPECT_DOUBLE_EQ(c.materials[2].initial.state[0].p, 1e5);
  EXPECT_EQ(c.geometry.shapes().size(), 4u);
  // Every pair is in the table: the two given, and estane-gas by default (bonded, 0 Pa).
  ASSERT_EQ(c.interfaces.pairs.size(), 3u);
  EXPECT_EQ(c.interfaces.between(1, 0).bond, BondKind::bonded);
  EXPECT_DOUBLE_EQ(c.interfaces.between(0, 1).cohesive_strength, 5e7);
  EXPECT_EQ(c.interfaces.between(0, 2).bond, BondKind::unbonded);
  EXPECT_EQ(c.interfaces.between(2, 1).bond, BondKind::bonded);
  EXPECT_DOUBLE_EQ(c.interfaces.between(1, 2).cohesive_strength, 0.0);
}

TEST(MaterialsDeck, EachFaultNamesItsParameter) {
  struct Case {
    std::string name;
    testing_helpers::DeckBuilder deck;
    std::string expected;
  };
  auto d = [](const std::string& n) { return testing_helpers::three_phase_deck("materials_bad_" + n); };
  const std::vector<Case> cases = {
      {"both", d("both").set("Material/eos", "stiffened_gas"), "Material: give either Material (one material filling the domain) or Materials"},
      {"top_initial", d("top_initial").set("Initial Condition/type", "uniform"),
       "Initial Condition: with Materials, each material has its own"},
      {"no_region", d("no_region").erase("Materials/gas/region"),
       "Materials/gas/region: required: the Geometry shape the material fills (shapes: below, pore, crystal, above)"},
      {"unknown_region", d("unknown_region").set("Materials/gas/region", "poor"),
       "Materials/gas/region: \"poor\" is not a Geometry shape (shapes: below, pore, crystal, above)"},
      {"bad_choice", d("bad_choice").set("Materials/estane/strength", "maxwel"), "Materials/estane/strength: \"maxwel\" is not a valid choice"},
      {"typo", d("typo").set("Materials/estane/strenght", "maxwell"), "Materials/estane/strenght: unknown parameter"},
      {"model_rule", d("model_rule").set("Materials/hmx/thermal", "constant_cv"),
       "Materials/hmx/chemistry: \"tarver\" needs thermal = hmx_cp_table"},
      {"state", d("state").set("Materials/gas/Initial Condition/Uniform/pressure", -2e5),
       "Materials/gas/Initial Condition/Uniform/pressure: -200000 Pa is not admissible"},
      {"material_name", d("material_name").set("Materials/h.mx/region", "crystal"),
       "Materials/h.mx: a material name may hold only letters, digits, '_' and '-'"},
      {"unknown_partner", d("unknown_partner").set("Interfaces/grain_boundary/materials", "binder, hmx"),
       "Interfaces/grain_boundary/materials: \"binder\" is not one of the Materials (hmx, estane, gas)"},
      {"one_partner", d("one_partner").set("Interfaces/grain_boundary/materials", "hmx"),
       "Interfaces/grain_boundary/materials: \"hmx\" must name two materials"},
      {"itself", d("itself").set("Interfaces/grain_boundary/materials", "hmx, hmx"),
       "Interfaces/grain_boundary/materials: a material cannot meet itself"},
      {"pair_twice", d("pair_twice").set("Interfaces/again/materials", "hmx, estane"),
       "Interfaces/again/materials: the pair hmx, estane is already given by Interfaces/grain_boundary"},
      {"unbonded_strength", d("unbonded_strength").set("Interfaces/pore_wall/cohesive_strength", 1e6),
       "Interfaces/pore_wall/cohesive_strength: 1000000 Pa given for an unbonded pair"},
      {"negative_strength", d("negative_strength").set("Interfaces/grain_boundary/cohesive_strength", -1.0),
       "Interfaces/grain_boundary/cohesive_strength: -1 is out of range"},
      {"interfaces_alone", testing_helpers::small_deck("materials_bad_alone").set("Interfaces/x/materials", "a, b"),
       "Interfaces: pairs given, but the deck has no Materials to pair"},
      {"geometry_alone", testing_helpers::small_deck("materials_bad_geometry").set("Geometry/c/radius", 1.0),
       "Geometry: shapes given, but only Materials fill shapes"},
  };
  for (const auto& c : cases) {
    const std::string message = input_error(c.deck);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": expected \"" << c.expected << "\" in: \"" << message << "\"";
  }
}

TEST(MaterialsDeck, MeshFaultsOfTheGhostFluidMethodAreDeckErrors) {
  const auto d = [](const std::string& n) { return testing_helpers::three_phase_deck("materials_mesh_" + n); };
  EXPECT_NE(input_error(d("oblong").set("Mesh/y_max", 2e-4)).find("with Materials the cells must be square"),
            std::string::npos);
  EXPECT_NE(input_error(d("small").set("Mesh/patch_cells_x", 4)).find("Mesh/patch_cells_x: 4; with Materials a patch needs at least 6"),
            std::string::npos);
  EXPECT_NE(input_error(d("void_piston").set("Boundary/y_low", "piston").set("Materials/hmx/region", "pore"))
                .find("Boundary/y_low: a piston side in void"),
            std::string::npos);
  EXPECT_NE(input_error(d("band").set("Levelsets/band_cells", 4.0)).find("Levelsets/band_cells"), std::string::npos);
}

TEST(MaterialsDeck, EachPistonPushesItsOwnMaterialsRankineHugoniotState) {
  // The piston on top pushes Estane: its inflow state is on Estane's Hugoniot, from Estane's
  // state at rest relative to the piston (the material moves at -500 m/s: Up = 1500 - 500).
  const RunConfig c = read_run_config(
      testing_helpers::three_phase_deck("materials_piston").set("Boundary/y_high", "piston").set("Boundary/piston_speed", 1500.0).list());
  EXPECT_EQ(c.piston_material[3], 1);
  EXPECT_EQ(c.piston_material[2], -1);
  // Us-Up Hugoniot of Estane (SPEC 2.2: rho0 1190, c0 1750, s 2.2): rho = rho0 Us / (Us - Up).
  const double up = 1000, us = 1750 + 2.2 * up;
  EXPECT_NEAR(c.boundaries.inflow_density[3], 1190 * us / (us - up), 1e-6 * 1190);
}
