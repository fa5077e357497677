// Malformed decks through the real executable: each must stop with exit code 2, one message
// that names the parameter and what is allowed, and no output directory (nothing half-written).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

struct Outcome {
  int exit_code;
  std::string output;
};

Outcome run_command(const std::string& cmd) {
  Outcome o{-1, ""};
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return o;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) o.output += buf.data();
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

// A valid small deck with one piece replaced; the output directory is unique per case.
std::string deck(const std::string& name, const std::string& mesh_extra, const std::string& other_lists = "",
                 const std::string& time_extra = "") {
  return "<ParameterList name=\"pbxshock\">\n"
         "<ParameterList name=\"Time\"><Parameter name=\"end_time\" type=\"double\" value=\"0.01\"/>" + time_extra +
         "</ParameterList>\n"
         "<ParameterList name=\"Mesh\"><Parameter name=\"cells_x\" type=\"int\" value=\"32\"/>"
         "<Parameter name=\"cells_y\" type=\"int\" value=\"32\"/>" + mesh_extra + "</ParameterList>\n" + other_lists +
         "<ParameterList name=\"Output\"><Parameter name=\"directory\" type=\"string\" value=\"bad_out_" + name +
         "\"/></ParameterList>\n</ParameterList>\n";
}

struct BadDeck {
  std::string name, text, expected;
};

void expect_rejected(const BadDeck& c) {
  const std::string path = "bad_" + c.name + ".xml";
  std::ofstream(path) << c.text;
  std::filesystem::remove_all("bad_out_" + c.name);
  const Outcome o = run_command(std::string(PBX_EXECUTABLE) + " " + path);
  EXPECT_EQ(o.exit_code, 2) << c.name << ": " << o.output;
  EXPECT_NE(o.output.find(c.expected), std::string::npos) << c.name << ": expected \"" << c.expected << "\" in: " << o.output;
  EXPECT_EQ(o.output.find("terminate called"), std::string::npos) << c.name;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << c.name << ": one line expected: " << o.output;
  EXPECT_FALSE(std::filesystem::exists("bad_out_" + c.name)) << c.name << ": output written despite the bad deck";
}

}  // namespace

TEST(BadDecks, EachIsRejectedWithItsOwnMessage) {
  const std::string bc_x_low_periodic =
      "<ParameterList name=\"Boundary\"><Parameter name=\"x_low\" type=\"string\" value=\"periodic\"/></ParameterList>";
  const std::vector<BadDeck> cases = {
      {"unclosed", "<ParameterList name=\"pbxshock\"><ParameterList name=\"Time\">", "not a valid XML deck: XML parse error"},
      {"typo", deck("typo", "<Parameter name=\"cels_x\" type=\"int\" value=\"32\"/>"),
       "Mesh/cels_x: unknown parameter (did you mean \"cells_x\"?)"},
      {"unknown_list", deck("unknown_list", "", "<ParameterList name=\"Meshh\"></ParameterList>"), "Meshh: unknown parameter"},
      {"wrong_type", deck("wrong_type", "<Parameter name=\"patch_cells_x\" type=\"string\" value=\"abc\"/>"),
       "Mesh/patch_cells_x: expected int, given string \"abc\"; allowed: int in [1, 4096]"},
      {"bad_int", deck("bad_int", "<Parameter name=\"patch_cells_y\" type=\"int\" value=\"12x\"/>"),
       "Mesh/patch_cells_y: \"12x\" is not an int"},
      {"cfl_range", deck("cfl_range", "", "", "<Parameter name=\"cfl\" type=\"double\" value=\"1.5\"/>"),
       "Time/cfl: 1.5 is out of range; allowed: double in (0, 1]"},
      {"bad_choice", deck("bad_choice", "", "<ParameterList name=\"Boundary\"><Parameter name=\"y_high\" type=\"string\" value=\"outlfow\"/></ParameterList>"),
       "Boundary/y_high: \"outlfow\" is not a valid choice; allowed: one of: outflow, reflecting, periodic, piston"},
      {"duplicate", deck("duplicate", "<Parameter name=\"cells_x\" type=\"int\" value=\"64\"/>"), "Mesh/cells_x: given twice"},
      {"no_divide", deck("no_divide", "<Parameter name=\"patch_cells_x\" type=\"int\" value=\"24\"/>"),
       "Mesh/patch_cells_x: 24 does not divide Mesh/cells_x = 32"},
      {"half_periodic", deck("half_periodic", "", bc_x_low_periodic), "Boundary/x_high: must be periodic because Boundary/x_low is periodic"},
      {"list_for_value", deck("list_for_value", "", "", "<ParameterList name=\"cfl\"></ParameterList>"),
       "Time/cfl: is a parameter, but a <ParameterList> was given"},
      {"bad_bool", deck("bad_bool", "", "<ParameterList name=\"Material\"><Parameter name=\"gamma\" type=\"bool\" value=\"maybe\"/></ParameterList>"),
       "Material/gamma: \"maybe\" is not a bool"},
      {"negative_density", deck("negative_density", "", "<ParameterList name=\"Initial Condition\"><ParameterList name=\"Uniform\">"
                                "<Parameter name=\"density\" type=\"double\" value=\"-1\"/></ParameterList></ParameterList>"),
       "Initial Condition/Uniform/density: -1 is out of range; allowed: double in (0, 1e+30]"},
      {"ideal_p_inf", deck("ideal_p_inf", "", "<ParameterList name=\"Material\"><Parameter name=\"p_inf\" type=\"double\" value=\"6e8\"/></ParameterList>"),
       "Material/p_inf: 600000000 given, but an ideal_gas has p_inf = 0"},
      {"bad_type_attr", deck("bad_type_attr", "<Parameter name=\"patch_cells_x\" type=\"float\" value=\"32\"/>"),
       "Mesh/patch_cells_x: type \"float\" is not one of: int, double, string, bool"},
      {"probe_outside", deck("probe_outside", "", "<ParameterList name=\"Probes\"><ParameterList name=\"p1\">"
                             "<Parameter name=\"end_x\" type=\"double\" value=\"2\"/></ParameterList></ParameterList>"),
       "Probes/p1: the line leaves the domain along x"},
      {"tarver_needs_table", deck("tarver_needs_table", "", "<ParameterList name=\"Material\"><Parameter name=\"chemistry\" type=\"string\" value=\"tarver\"/></ParameterList>"),
       "Material/chemistry: \"tarver\" needs thermal = hmx_cp_table"},
      {"melt_without_strength", deck("melt_without_strength", "", "<ParameterList name=\"Material\"><Parameter name=\"melting\" type=\"bool\" value=\"true\"/></ParameterList>"),
       "Material/melting: true needs a strength model"},
      {"rubbery_above_glassy", deck("rubbery_above_glassy", "", "<ParameterList name=\"Material\"><Parameter name=\"strength\" type=\"string\" value=\"maxwell\"/>"
                                    "<ParameterList name=\"Maxwell\"><Parameter name=\"rubbery_modulus\" type=\"double\" value=\"2e9\"/></ParameterList></ParameterList>"),
       "Material/Maxwell/glassy_modulus: 1000000000 Pa must exceed rubbery_modulus 2000000000 Pa"},
      {"too_many_branches", deck("too_many_branches", "", "<ParameterList name=\"Material\"><Parameter name=\"strength\" type=\"string\" value=\"maxwell\"/>"
                                 "<ParameterList name=\"Maxwell\"><Parameter name=\"lumping\" type=\"bool\" value=\"false\"/><Parameter name=\"branches\" type=\"int\" value=\"40\"/></ParameterList></ParameterList>"),
       "Material/Maxwell: 41 transported branches, at most 24"},
      {"tension_state", deck("tension_state", "", "<ParameterList name=\"Material\"><Parameter name=\"eos\" type=\"string\" value=\"us_up\"/></ParameterList>"
                             "<ParameterList name=\"Initial Condition\"><ParameterList name=\"Uniform\"><Parameter name=\"density\" type=\"double\" value=\"100\"/><Parameter name=\"pressure\" type=\"double\" value=\"-5e9\"/></ParameterList></ParameterList>"),
       "Initial Condition/Uniform/pressure: the state (density 100 kg/m^3) has no real sound speed in this EOS"},
  };
  ASSERT_GE(cases.size(), 10u);
  for (const auto& c : cases) expect_rejected(c);
}

TEST(BadDecks, MissingFileAndBadOption) {
  Outcome o = run_command(std::string(PBX_EXECUTABLE) + " does_not_exist.xml");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("does_not_exist.xml: cannot open the deck file"), std::string::npos) << o.output;
  o = run_command(std::string(PBX_EXECUTABLE) + " --frobnicate");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown option --frobnicate"), std::string::npos) << o.output;
}

TEST(Describe, DocsDecksMdMatchesTheValidators) {
  const Outcome o = run_command(std::string(PBX_EXECUTABLE) + " --describe --markdown");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(std::string(PBX_SOURCE_DIR) + "/docs/decks.md");
  const std::string committed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(committed, o.output) << "docs/decks.md is stale: regenerate it with pbxshock --describe --markdown > docs/decks.md";
  const Outcome help = run_command(std::string(PBX_EXECUTABLE) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("usage: pbxshock DECK.xml"), std::string::npos);
}
