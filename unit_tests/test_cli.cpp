// The user's command line through the real executable: --version, --check and -s overrides.
// Overrides must be validated exactly like deck values (the same message for the same bad
// value) and must appear in deck_defaulted.xml.
#include <gtest/gtest.h>

#include <Teuchos_XMLParameterListHelpers.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "deck_builder.hpp"
#include "input/deck_reader.hpp"
#include "run_command.hpp"

using testing_helpers::run_command;
using testing_helpers::test_output_path;

namespace {

const std::string exe = PBX_EXECUTABLE;

// The tests' small deck (deck_builder.hpp) as a file of the build tree, with `mesh_extra` (raw
// XML) added to its Mesh list; its outputs go to cli_out_<name>.
std::string small_deck(const std::string& name, const std::string& mesh_extra = "") {
  const std::string path = test_output_path("cli_" + name + ".xml");
  const auto deck = testing_helpers::small_deck("cli_out_" + name).set("Time/end_time", 0.005);
  std::ofstream(path) << (mesh_extra.empty() ? deck.xml() : deck.xml_with("Mesh", mesh_extra));
  std::filesystem::remove_all(test_output_path("cli_out_" + name));
  return path;
}

}  // namespace

TEST(CommandLine, VersionNamesCommitSpaceAndKokkos) {
  const auto o = run_command(exe + " --version");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("^pbxshock [0-9]+\\.[0-9]+"))) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("\ngit commit ([0-9a-f]{12}(-dirty)?|unknown)"))) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("\nexecution space (OpenMP|Serial|Cuda)\n"))) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("\nKokkos [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << o.output;
}

TEST(CommandLine, CheckPrintsTheDefaultedDeckAndRunsNothing) {
  const std::string deck = small_deck("check");
  const auto o = run_command(exe + " --check " + deck + " 2>/dev/null");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_FALSE(std::filesystem::exists(test_output_path("cli_out_check"))) << "--check made output";
  // The printed deck is a deck: it reads back, keeps the user's values and has the defaults.
  const auto printed = pbxshock::read_deck_string(o.output, "--check output");
  EXPECT_EQ(printed.sublist("Mesh").get<int>("cells_x"), 32);
  EXPECT_EQ(printed.sublist("Time").get<double>("cfl"), 0.5);
  EXPECT_TRUE(printed.sublist("Numerics").get<bool>("positivity_limiter"));
}

TEST(CommandLine, CheckRejectsABadDeckWithExitTwo) {
  const std::string deck = small_deck("check_bad", "<Parameter name=\"cells_z\" type=\"int\" value=\"0\"/>");
  const auto o = run_command(exe + " --check " + deck);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("Mesh/cells_z: 0 is out of range"), std::string::npos) << o.output;
}

TEST(CommandLine, OverridesAreRecordedInTheDefaultedDeck) {
  const std::string deck = small_deck("override");
  const auto o = run_command(exe + " " + deck + " -s Mesh/cells_x=48 -s Time/end_time=0.004 -s Numerics/positivity_limiter=false");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto written = pbxshock::read_deck_file(test_output_path("cli_out_override/deck_defaulted.xml"));
  EXPECT_EQ(written.sublist("Mesh").get<int>("cells_x"), 48);
  EXPECT_EQ(written.sublist("Mesh").get<int>("cells_y"), 32);  // the deck's own value is kept
  EXPECT_EQ(written.sublist("Time").get<double>("end_time"), 0.004);
  EXPECT_FALSE(written.sublist("Numerics").get<bool>("positivity_limiter"));
}

TEST(CommandLine, BadOverridesGetTheDecksOwnMessages) {
  // The same bad value written in the deck and given with -s: the same one-line message.
  struct Case {
    std::string override_text, deck_extra, expected;
  };
  const Case cases[] = {
      {"Mesh/cells_z=0", "<Parameter name=\"cells_z\" type=\"int\" value=\"0\"/>", "Mesh/cells_z: 0 is out of range"},
      {"Mesh/cells_z=12x", "<Parameter name=\"cells_z\" type=\"int\" value=\"12x\"/>", "Mesh/cells_z: \"12x\" is not an int"},
      {"Mesh/cels_z=3", "<Parameter name=\"cels_z\" type=\"int\" value=\"3\"/>", "Mesh/cels_z: unknown parameter (did you mean \"cells_z\"?)"},
  };
  for (const auto& c : cases) {
    const auto by_override = run_command(exe + " --check " + small_deck("bad_override") + " -s " + c.override_text);
    const auto in_deck = run_command(exe + " --check " + small_deck("bad_in_deck", c.deck_extra));
    EXPECT_EQ(by_override.exit_code, 2) << by_override.output;
    EXPECT_EQ(in_deck.exit_code, 2) << in_deck.output;
    EXPECT_NE(by_override.output.find(c.expected), std::string::npos) << by_override.output;
    // Identical but for the source name a parse error carries (the deck file's path).
    auto strip = [](std::string s) { return s.substr(s.find("Mesh/")); };
    EXPECT_EQ(strip(by_override.output), strip(in_deck.output));
  }
  const auto no_equals = run_command(exe + " --check " + small_deck("no_equals") + " -s Mesh/cells_x");
  EXPECT_EQ(no_equals.exit_code, 2);
  EXPECT_NE(no_equals.output.find("expected Path/name=value"), std::string::npos) << no_equals.output;
  const auto dangling = run_command(exe + " --check " + small_deck("dangling") + " -s");
  EXPECT_EQ(dangling.exit_code, 2);
  EXPECT_NE(dangling.output.find("-s: needs Path/name=value"), std::string::npos) << dangling.output;
}
