// Malformed decks through the real executable: each must stop with exit code 2, one message
// that names the parameter and what is allowed, and no output directory (nothing half-written).
// Each case is the small deck of deck_builder.hpp with one fault, set through the builder
// where a parameter list can hold it, and as deck text where only the XML can: a parse error,
// a value that is not an int or a bool, an unknown type attribute, a name given twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "deck_builder.hpp"
#include "run_command.hpp"
#include "test_paths.hpp"

using testing_helpers::run_command;
using testing_helpers::test_output_path;

namespace {

struct BadDeck {
  std::string name, text, expected;
};

// The valid deck that case `name` breaks; its output directory is unique per case.
testing_helpers::DeckBuilder deck(const std::string& name) { return testing_helpers::small_deck("bad_out_" + name); }

void expect_rejected(const BadDeck& c) {
  const std::string path = test_output_path("bad_" + c.name + ".xml"), out = test_output_path("bad_out_" + c.name);
  std::ofstream(path) << c.text;
  std::filesystem::remove_all(out);
  const auto o = run_command(std::string(PBX_EXECUTABLE) + " '" + path + "'");
  EXPECT_EQ(o.exit_code, 2) << c.name << ": " << o.output;
  EXPECT_NE(o.output.find(c.expected), std::string::npos) << c.name << ": expected \"" << c.expected << "\" in: " << o.output;
  EXPECT_EQ(o.output.find("terminate called"), std::string::npos) << c.name;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << c.name << ": one line expected: " << o.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << c.name << ": output written despite the bad deck";
}

}  // namespace

TEST(BadDecks, EachIsRejectedWithItsOwnMessage) {
  const std::vector<BadDeck> cases = {
      {"unclosed", "<ParameterList name=\"pbxshock\"><ParameterList name=\"Time\">", "not a valid XML deck: XML parse error"},
      {"typo", deck("typo").set("Mesh/cels_x", 32).xml(), "Mesh/cels_x: unknown parameter (did you mean \"cells_x\"?)"},
      {"unknown_list", deck("unknown_list").sublist("Meshh").xml(), "Meshh: unknown parameter"},
      {"wrong_type", deck("wrong_type").set("Mesh/patch_cells_x", "abc").xml(),
       "Mesh/patch_cells_x: expected int, given string \"abc\"; allowed: int in [1, 4096]"},
      {"bad_int", deck("bad_int").xml_with("Mesh", "<Parameter name=\"patch_cells_y\" type=\"int\" value=\"12x\"/>"),
       "Mesh/patch_cells_y: \"12x\" is not an int"},
      {"cfl_range", deck("cfl_range").set("Time/cfl", 1.5).xml(), "Time/cfl: 1.5 is out of range; allowed: double in (0, 1]"},
      {"bad_choice", deck("bad_choice").set("Boundary/y_high", "outlfow").xml(),
       "Boundary/y_high: \"outlfow\" is not a valid choice; allowed: one of: outflow, reflecting, periodic, piston"},
      {"duplicate", deck("duplicate").xml_with("Mesh", "<Parameter name=\"cells_x\" type=\"int\" value=\"64\"/>"),
       "Mesh/cells_x: given twice"},
      {"no_divide", deck("no_divide").set("Mesh/patch_cells_x", 24).xml(), "Mesh/patch_cells_x: 24 does not divide Mesh/cells_x = 32"},
      {"half_periodic", deck("half_periodic").set("Boundary/x_low", "periodic").xml(),
       "Boundary/x_high: must be periodic because Boundary/x_low is periodic"},
      {"list_for_value", deck("list_for_value").sublist("Time/cfl").xml(), "Time/cfl: is a parameter, but a <ParameterList> was given"},
      {"bad_bool", deck("bad_bool").xml_with("Material", "<Parameter name=\"gamma\" type=\"bool\" value=\"maybe\"/>"),
       "Material/gamma: \"maybe\" is not a bool"},
      {"negative_density", deck("negative_density").set("Initial Condition/Uniform/density", -1.0).xml(),
       "Initial Condition/Uniform/density: -1 is out of range; allowed: double in (0, 1e+30]"},
      {"ideal_p_inf", deck("ideal_p_inf").set("Material/p_inf", 6e8).xml(),
       "Material/p_inf: 600000000 given, but an ideal_gas has p_inf = 0"},
      {"bad_type_attr", deck("bad_type_attr").xml_with("Mesh", "<Parameter name=\"patch_cells_x\" type=\"float\" value=\"32\"/>"),
       "Mesh/patch_cells_x: type \"float\" is not one of: int, double, string, bool"},
      {"probe_outside", deck("probe_outside").set("Probes/p1/end_x", 2.0).xml(), "Probes/p1: the line leaves the domain along x"},
      {"tarver_needs_table", deck("tarver_needs_table").set("Material/chemistry", "tarver").xml(),
       "Material/chemistry: \"tarver\" needs thermal = hmx_cp_table"},
      {"melt_without_strength", deck("melt_without_strength").set("Material/melting", true).xml(),
       "Material/melting: true needs a strength model"},
      {"rubbery_above_glassy",
       deck("rubbery_above_glassy").set("Material/strength", "maxwell").set("Material/Maxwell/rubbery_modulus", 2e9).xml(),
       "Material/Maxwell/glassy_modulus: 1000000000 Pa must exceed rubbery_modulus 2000000000 Pa"},
      {"too_many_branches",
       deck("too_many_branches")
           .set("Material/strength", "maxwell")
           .set("Material/Maxwell/lumping", false)
           .set("Material/Maxwell/branches", 40)
           .xml(),
       "Material/Maxwell: 41 transported branches, at most 24"},
      {"tension_state",
       deck("tension_state")
           .set("Material/eos", "us_up")
           .set("Initial Condition/Uniform/density", 100.0)
           .set("Initial Condition/Uniform/pressure", -5e9)
           .xml(),
       "Initial Condition/Uniform/pressure: the state (density 100 kg/m^3) has no real sound speed in this EOS"},
      {"hotspot_word", deck("hotspot_word").set("Output/hotspot_temperatures", "1000, hot").xml(),
       "Output/hotspot_temperatures: \"hot\" is not a number"},
      {"hotspot_order", deck("hotspot_order").set("Output/hotspot_temperatures", "2000, 1000").xml(),
       "Output/hotspot_temperatures: the temperatures must increase (1000 after 2000)"},
      {"hotspot_count", deck("hotspot_count").set("Output/hotspot_temperatures", "1 2 3 4 5").xml(),
       "Output/hotspot_temperatures: 5 temperatures, at most 4"},
      {"hotspot_zero", deck("hotspot_zero").set("Output/hotspot_temperatures", "0").xml(),
       "Output/hotspot_temperatures: 0 K is not above 0 K"},
      {"level_range", deck("level_range").set("Mesh/max_level", 4).xml(),
       "Mesh/max_level: 4 is out of range; allowed: int in [0, 3]"},
      {"refined_small_patch", deck("refined_small_patch").set("Mesh/max_level", 1).set("Mesh/patch_cells_x", 4).xml(),
       "Mesh/patch_cells_x: 4 with Mesh/max_level 1; a refined mesh needs an even number of cells per patch"},
      {"refine_nothing", deck("refine_nothing").set("Mesh/max_level", 2).set("Refinement/density_jump", 0.0).xml(),
       "Refinement/density_jump: Mesh/max_level is 2 but every criterion is off and there is no static box"},
      {"half_box", deck("half_box").set("Mesh/max_level", 1).set("Refinement/box_x_max", 0.5).xml(),
       "Refinement/box_x_min: the static box needs box_<axis>_max > box_<axis>_min along each of the 2 axes"},
      {"box_outside", deck("box_outside").set("Refinement/box_x_min", 2.0).set("Refinement/box_x_max", 3.0)
                          .set("Refinement/box_y_max", 1.0).xml(),
       "Refinement/box_x_min: the static box [2, 3] m lies outside the domain along x"},
      {"coarsen_range", deck("coarsen_range").set("Refinement/coarsen_fraction", 1.0).xml(),
       "Refinement/coarsen_fraction: 1 is out of range; allowed: double in (0, 1)"},
      // 2 cells against a front's 0.5 x 5 = 2.5 between regrids.
      {"buffer_too_thin", deck("buffer_too_thin").set("Mesh/max_level", 1).set("Refinement/buffer_cells", 2).xml(),
       "Refinement/buffer_cells: 2 cells is less than a front may cross between two regrids (Time/cfl 0.5 x "
       "regrid_every 5)"},
      {"temperature_reference_above", deck("temperature_reference_above").set("Mesh/max_level", 1)
                                          .set("Refinement/temperature", 600.0).set("Refinement/temperature_reference", 700.0).xml(),
       "Refinement/temperature_reference: 700 K is not below Refinement/temperature 600 K"},
  };
  ASSERT_GE(cases.size(), 10u);
  for (const auto& c : cases) expect_rejected(c);
}

TEST(BadDecks, MissingFileAndBadOption) {
  auto o = run_command(std::string(PBX_EXECUTABLE) + " does_not_exist.xml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("does_not_exist.xml: cannot open the deck file"), std::string::npos) << o.output;
  o = run_command(std::string(PBX_EXECUTABLE) + " --frobnicate");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown option --frobnicate"), std::string::npos) << o.output;
}

TEST(Describe, DocsDecksMdMatchesTheValidators) {
  const auto o = run_command(std::string(PBX_EXECUTABLE) + " --describe --markdown");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(std::string(PBX_SOURCE_DIR) + "/docs/decks.md");
  const std::string committed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(committed, o.output) << "docs/decks.md is stale: regenerate it with pbxshock --describe --markdown > docs/decks.md";
  const auto help = run_command(std::string(PBX_EXECUTABLE) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("usage: pbxshock DECK.xml"), std::string::npos);
}
