// Declarations of valid deck parameters. Each module declares its sublist with name, type,
// unit, default, doc string and a validator (number range or list of choices); the same
// declarations drive validation, `pbxshock --describe` and docs/decks.md.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pbxshock {

enum class ParamType { integer, real, string, boolean };
const char* type_name(ParamType t);
// A number as a user would write it (12 significant digits, no trailing zeros).
std::string number_text(double v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;  // "" for dimensionless
  std::string doc;
  double default_number = 0;
  std::string default_string;
  bool default_bool = false;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;  // non-empty: the string must be one of these

  std::string default_text() const;
  std::string allowed_text() const;
};

struct ListSpec {
  std::string name;
  std::string doc;
  std::vector<ParamSpec> params;
  std::vector<ListSpec> sublists;
  // When set, the list also takes any number of user-named sublists of this form (probes).
  std::shared_ptr<ListSpec> item;

  // Builders that keep module declarations short.
  ListSpec& real(const std::string& n, double def, const std::string& unit, const std::string& doc,
                 double min = -std::numeric_limits<double>::infinity(),
                 double max = std::numeric_limits<double>::infinity(), bool min_exclusive = false,
                 bool max_exclusive = false);
  ListSpec& integer(const std::string& n, long def, const std::string& doc, long min, long max);
  ListSpec& choice(const std::string& n, const std::string& def, const std::vector<std::string>& choices,
                   const std::string& doc);
  ListSpec& text(const std::string& n, const std::string& def, const std::string& doc);
  ListSpec& flag(const std::string& n, bool def, const std::string& doc);
  ListSpec& sublist(const ListSpec& s) { sublists.push_back(s); return *this; }
};

}  // namespace pbxshock
