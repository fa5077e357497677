// Strict conversion of Teuchos' XML object tree into a ParameterList.
#include "input/deck_reader.hpp"

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLObject.hpp>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <set>

#include "core/error.hpp"

namespace pbxshock {

namespace {

// Teuchos exception texts carry file/line noise; the last non-empty line is the message.
std::string last_line(const std::string& what) {
  std::string best, line;
  for (char c : what + "\n") {
    if (c == '\n') {
      if (line.find_first_not_of(" \t") != std::string::npos) best = line;
      line.clear();
    } else {
      line += c;
    }
  }
  return best;
}

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "/" + name; }

long parse_int(const std::string& path, const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0)
    throw InputError(path + ": \"" + v + "\" is not an int");
  return x;
}

double parse_double(const std::string& path, const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || errno != 0)
    throw InputError(path + ": \"" + v + "\" is not a number");
  return x;
}

bool parse_bool(const std::string& path, const std::string& v) {
  if (v == "true" || v == "True" || v == "TRUE" || v == "1") return true;
  if (v == "false" || v == "False" || v == "FALSE" || v == "0") return false;
  throw InputError(path + ": \"" + v + "\" is not a bool (use true or false)");
}

void convert_list(const Teuchos::XMLObject& xml, const std::string& path, Teuchos::ParameterList& out) {
  std::set<std::string> seen;
  for (int n = 0; n < xml.numChildren(); ++n) {
    const Teuchos::XMLObject& child = xml.getChild(n);
    const std::string tag = child.getTag();
    if (tag != "Parameter" && tag != "ParameterList")
      throw InputError(path + ": unexpected element <" + tag + ">; a deck holds only <Parameter> and <ParameterList>");
    if (!child.hasAttribute("name"))
      throw InputError(path + ": a <" + tag + "> has no name attribute");
    const std::string name = child.getAttribute("name");
    const std::string here = join(path, name);
    if (!seen.insert(name).second) throw InputError(here + ": given twice");
    if (tag == "ParameterList") {
      convert_list(child, here, out.sublist(name));
      continue;
    }
    if (!child.hasAttribute("type")) throw InputError(here + ": no type attribute (int, double, string or bool)");
    if (!child.hasAttribute("value")) throw InputError(here + ": no value attribute");
    const std::string type = child.getAttribute("type"), value = child.getAttribute("value");
    if (type == "int") out.set(name, int(parse_int(here, value)));
    else if (type == "double") out.set(name, parse_double(here, value));
    else if (type == "string") out.set(name, value);
    else if (type == "bool") out.set(name, parse_bool(here, value));
    else throw InputError(here + ": type \"" + type + "\" is not one of: int, double, string, bool");
  }
}

Teuchos::ParameterList convert_root(const Teuchos::XMLObject& root) {
  if (root.getTag() != "ParameterList")
    throw InputError("deck: the top element must be <ParameterList>, found <" + root.getTag() + ">");
  Teuchos::ParameterList out(root.hasAttribute("name") ? root.getAttribute("name") : "pbxshock");
  convert_list(root, "", out);
  return out;
}

}  // namespace

namespace {
// Parses with Teuchos' XML reader, turning its exceptions into one InputError line.
template <class Source>
Teuchos::ParameterList parse(const Source& source, const std::string& name) {
  Teuchos::XMLObject root;
  try {
    root = source.getObject();
  } catch (const std::exception& e) {
    throw InputError(name + ": not a valid XML deck: " + last_line(e.what()));
  }
  return convert_root(root);
}
}  // namespace

Teuchos::ParameterList read_deck_file(const std::string& path) {
  if (!std::ifstream(path).good()) throw InputError(path + ": cannot open the deck file");
  return parse(Teuchos::FileInputSource(path), path);
}

Teuchos::ParameterList read_deck_string(const std::string& xml, const std::string& source_name) {
  return parse(Teuchos::StringInputSource(xml), source_name);
}

}  // namespace pbxshock
