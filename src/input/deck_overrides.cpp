// Command-line overrides: walk the schema along the path to find the declared type, then set
// the value through the deck reader's own typed conversion.
#include "input/deck_overrides.hpp"

#include <vector>

#include "core/error.hpp"
#include "input/deck_reader.hpp"

namespace pbxshock {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : path + "/") {
    if (c != '/') {
      part += c;
      continue;
    }
    parts.push_back(part);
    part.clear();
  }
  return parts;
}

const char* xml_type(ParamType t) {
  switch (t) {
    case ParamType::integer: return "int";
    case ParamType::real: return "double";
    case ParamType::string: return "string";
    case ParamType::boolean: return "bool";
  }
  return "string";
}

}  // namespace

void apply_override(Teuchos::ParameterList& user, const ListSpec& schema, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw InputError("-s " + assignment + ": expected Path/name=value, for example -s Mesh/cells_x=512");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const std::vector<std::string> parts = split_path(path);
  for (const auto& p : parts)
    if (p.empty()) throw InputError("-s " + assignment + ": the path \"" + path + "\" has an empty name");
  Teuchos::ParameterList* list = &user;
  const ListSpec* spec = &schema;
  std::string here;
  for (size_t n = 0; n + 1 < parts.size(); ++n) {
    here += (n ? "/" : "") + parts[n];
    if (list->isParameter(parts[n]) && !list->isSublist(parts[n]))
      throw InputError(here + ": is a parameter in the deck, so -s " + path + " cannot set something inside it");
    list = &list->sublist(parts[n]);
    const ListSpec* next = nullptr;
    if (spec)
      for (const auto& s : spec->sublists)
        if (s.name == parts[n]) next = &s;
    if (spec && !next && spec->item) next = spec->item.get();
    spec = next;  // null: unknown, the validator will say so
  }
  const std::string& name = parts.back();
  const std::string full = here.empty() ? name : here + "/" + name;
  const ParamSpec* param = nullptr;
  if (spec)
    for (const auto& p : spec->params)
      if (p.name == name) param = &p;
  if (list->isSublist(name))
    throw InputError(full + ": is a <ParameterList>, so -s cannot give it a single value");
  // An integer text given to a real parameter is a double ("-s Time/end_time=1").
  set_parameter_text(*list, name, full, param ? xml_type(param->type) : "string", value);
}

}  // namespace pbxshock
