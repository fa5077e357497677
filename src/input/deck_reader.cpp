// Strict conversion of Teuchos' XML object tree into a ParameterList.
#include "input/deck_reader.hpp"

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLObject.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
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
  // Decks hold 32-bit ints: without this, 4294967360 would silently become 64.
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    throw InputError(path + ": \"" + v + "\" is out of the int range");
  return x;
}

double parse_double(const std::string& path, const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0')
    throw InputError(path + ": \"" + v + "\" is not a number");
  // strtod flags underflow too (4.9e-324 is a valid, subnormal double): only overflow is an error.
  if (errno == ERANGE && std::fabs(x) > 1)
    throw InputError(path + ": \"" + v + "\" is out of the double range");
  return x;
}

bool parse_bool(const std::string& path, const std::string& v) {
  if (v == "true" || v == "True" || v == "TRUE" || v == "1") return true;
  if (v == "false" || v == "False" || v == "FALSE" || v == "0") return false;
  throw InputError(path + ": \"" + v + "\" is not a bool (use true or false)");
}

// Far deeper than any deck (the schema nests three levels), shallow enough that a malformed
// deck of thousands of nested lists is an InputError, not a stack overflow.
constexpr int max_list_depth = 32;

void convert_list(const Teuchos::XMLObject& xml, const std::string& path, Teuchos::ParameterList& out, int depth = 0) {
  if (depth > max_list_depth)
    throw InputError((path.size() > 200 ? path.substr(0, 200) + "..." : path) + ": lists nested more than " +
                     std::to_string(max_list_depth) + " levels deep");
  std::set<std::string> seen;
  for (int n = 0; n < xml.numChildren(); ++n) {
    const Teuchos::XMLObject& child = xml.getChild(n);
    const std::string tag = child.getTag();
    // Teuchos' own XML writer (deck_defaulted.xml, `pbxshock --check`) ends the root list with
    // an empty <Validators/>: such a deck reads back as it was written.
    if (tag == "Validators" && path.empty() && child.numChildren() == 0) continue;
    const std::string where = path.empty() ? std::string("deck") : path;  // no ": ..." message at the top
    if (tag != "Parameter" && tag != "ParameterList")
      throw InputError(where + ": unexpected element <" + tag + ">; a deck holds only <Parameter> and <ParameterList>");
    if (!child.hasAttribute("name"))
      throw InputError(where + ": a <" + tag + "> has no name attribute");
    const std::string name = child.getAttribute("name");
    const std::string here = join(path, name);
    if (!seen.insert(name).second) throw InputError(here + ": given twice");
    if (tag == "ParameterList") {
      convert_list(child, here, out.sublist(name), depth + 1);
      continue;
    }
    if (!child.hasAttribute("type")) throw InputError(here + ": no type attribute (int, double, string or bool)");
    if (!child.hasAttribute("value")) throw InputError(here + ": no value attribute");
    set_parameter_text(out, name, here, child.getAttribute("type"), child.getAttribute("value"));
  }
}

Teuchos::ParameterList convert_root(const Teuchos::XMLObject& root) {
  if (root.getTag() != "ParameterList")
    throw InputError("deck: the top element must be <ParameterList>, found <" + root.getTag() + ">");
  // Decks are checked strictly everywhere, the root's name too: another name is most likely
  // another program's ParameterList, given to pbxshock by mistake.
  if (!root.hasAttribute("name") || root.getAttribute("name") != "pbxshock")
    throw InputError("deck: the top <ParameterList> must be named \"pbxshock\", found " +
                     (root.hasAttribute("name") ? "name=\"" + root.getAttribute("name") + "\"" : std::string("no name")));
  Teuchos::ParameterList out("pbxshock");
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

void set_parameter_text(Teuchos::ParameterList& list, const std::string& name, const std::string& path,
                        const std::string& type, const std::string& value) {
  if (type == "int") list.set(name, int(parse_int(path, value)));
  else if (type == "double") list.set(name, parse_double(path, value));
  else if (type == "string") list.set(name, value);
  else if (type == "bool") list.set(name, parse_bool(path, value));
  else throw InputError(path + ": type \"" + type + "\" is not one of: int, double, string, bool");
}

Teuchos::ParameterList read_deck_file(const std::string& path) {
  if (!std::ifstream(path).good()) throw InputError(path + ": cannot open the deck file");
  return parse(Teuchos::FileInputSource(path), path);
}

Teuchos::ParameterList read_deck_string(const std::string& xml, const std::string& source_name) {
  return parse(Teuchos::StringInputSource(xml), source_name);
}

}  // namespace pbxshock
