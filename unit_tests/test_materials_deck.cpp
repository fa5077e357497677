// Decks with several materials (issue 9, item 1): the Materials, Geometry and Interfaces
// lists are read into one setup per material (its composition, the shape it fills and its
// own initial condition) and a table of every material pair; each fault names its parameter.
// The run itself refuses such a deck with one clear line until the ghost-fluid solver exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "deck_builder.hpp"
#include "run/run_config.hpp"
#include "run_command.hpp"
#include "test_paths.hpp"

using namespace pbxshock;

namespace {

// A three-phase deck: an HMX crystal below y = 50 um with a round pore cut out, Estane above,
// and a gas filling the pore; the HMX-Estane pair is bonded with 50 MPa, HMX-gas unbonded.
testing_helpers::DeckBuilder three_phase_deck(const std::string& name) {
  auto d = testing_helpers::small_deck(name);
  d.set("Mesh/x_max", 1e-4).set("Mesh/y_max", 1e-4).set("Time/end_time", 1e-9);
  d.set("Geometry/below/type", "half_plane").set("Geometry/below/y", 5e-5);
  d.set("Geometry/pore/type", "circle").set("Geometry/pore/x", 5e-5).set("Geometry/pore/y", 2.5e-5).set("Geometry/pore/radius", 1e-5);
  d.set("Geometry/crystal/type", "difference").set("Geometry/crystal/of", "below, pore");
  d.set("Geometry/above/type", "half_plane").set("Geometry/above/y", 5e-5).set("Geometry/above/normal_y", -1.0);
  d.set("Materials/hmx/region", "crystal")
      .set("Materials/hmx/eos", "hmx_birch_murnaghan")
      .set("Materials/hmx/thermal", "hmx_cp_table")
      .set("Materials/hmx/strength", "elastic_plastic")
      .set("Materials/hmx/chemistry", "tarver")
      .set("Materials/hmx/Initial Condition/Uniform/density", 1900.0)
      .set("Materials/hmx/Initial Condition/Uniform/pressure", 0.0);
  d.set("Materials/estane/region", "above")
      .set("Materials/estane/eos", "us_up")
      .set("Materials/estane/cv", 2076.0)
      .set("Materials/estane/reference_temperature", 298.14)
      .set("Materials/estane/strength", "maxwell")
      .set("Materials/estane/Initial Condition/Uniform/density", 1190.0)
      .set("Materials/estane/Initial Condition/Uniform/pressure", 0.0)
      .set("Materials/estane/Initial Condition/Uniform/velocity_y", -500.0);
  d.set("Materials/gas/region", "pore")
      .set("Materials/gas/Initial Condition/Uniform/density", 1.2)
      .set("Materials/gas/Initial Condition/Uniform/pressure", 1e5);
  d.set("Interfaces/grain_boundary/materials", "estane, hmx").set("Interfaces/grain_boundary/cohesive_strength", 5e7);
  d.set("Interfaces/pore_wall/materials", "hmx gas").set("Interfaces/pore_wall/bond", "unbonded");
  return d;
}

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
  const RunConfig c = read_run_config(three_phase_deck("materials_read").list());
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
  auto d = [](const std::string& n) { return three_phase_deck("materials_bad_" + n); };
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

TEST(MaterialsDeck, CheckAcceptsItAndARunRefusesItInOneLine) {
  const auto deck = three_phase_deck("materials_run");
  const std::string path = testing_helpers::test_output_path("materials_run.xml");
  const std::string out = testing_helpers::test_output_path("materials_run");
  std::ofstream(path) << deck.xml();
  std::filesystem::remove_all(out);
  const auto check = testing_helpers::run_command(std::string(PBX_EXECUTABLE) + " --check '" + path + "'");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const auto run = testing_helpers::run_command(std::string(PBX_EXECUTABLE) + " '" + path + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("Materials: 3 materials read and checked, but this version runs one Material filling the "
                            "domain; the multi-material (ghost-fluid) solver is not implemented yet"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}
