// The tests' one way of making a deck: start from a valid small deck (small_deck) and change it
// by path, `set("Mesh/cells_x", 400)`, with typed values, instead of writing XML text. The deck
// is a Teuchos::ParameterList, as read_deck_file would return it; xml() gives it as deck text
// for tests that run the executable.
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include <Teuchos_ParameterList.hpp>

#include "test_paths.hpp"

namespace testing_helpers {

class DeckBuilder {
 public:
  explicit DeckBuilder(Teuchos::ParameterList base) : deck_(std::move(base)) {}

  // Sets parameter `path` ("List/Sublist/name"), creating the lists on the way. The C++ type
  // is the deck type (int, double, bool or string, as type="..." in a deck file); others
  // would only fail later, in the validator, so they do not compile.
  template <class T>
  DeckBuilder& set(const std::string& path, const T& value) {
    static_assert(std::is_same_v<T, int> || std::is_same_v<T, double> || std::is_same_v<T, bool> ||
                      std::is_same_v<T, std::string>,
                  "a deck value is an int, a double, a bool or a std::string");
    std::string name;
    parent(path, &name).set(name, value);
    return *this;
  }
  DeckBuilder& set(const std::string& path, const char* value) { return set(path, std::string(value)); }
  // An empty list at `path` (a list, or a list where a value belongs, for the bad-deck tests).
  DeckBuilder& sublist(const std::string& path) {
    std::string name;
    parent(path, &name).sublist(name);
    return *this;
  }
  // Removes the parameter or list at `path`, which must exist.
  DeckBuilder& erase(const std::string& path) {
    std::string name;
    if (!parent(path, &name).remove(name, false)) throw std::logic_error("deck builder: nothing at " + path);
    return *this;
  }

  const Teuchos::ParameterList& list() const { return deck_; }
  // The deck as XML text, in the form a user writes (Teuchos' own writer adds ids, doc strings
  // and a <Validators/> element, which a deck may not hold). Doubles keep 17 digits, so the
  // text reads back to the same values.
  std::string xml() const {
    std::string text = "<ParameterList name=\"" + escaped(deck_.name()) + "\">\n";
    append_xml(deck_, "  ", &text);
    return text + "</ParameterList>\n";
  }
  // The deck as XML text with `fragment` (raw text, for faults that only deck text can hold)
  // appended to the list at `list_path`, which is created if missing.
  std::string xml_with(const std::string& list_path, const std::string& fragment) const {
    const std::string marker = "pbx_deck_builder_fragment";
    DeckBuilder marked = *this;
    marked.set(list_path + "/" + marker, std::string());
    std::string text = marked.xml();
    const size_t at = text.find("name=\"" + marker + "\"");
    const size_t begin = text.rfind('<', at), end = text.find("/>", at);
    if (at == std::string::npos || begin == std::string::npos || end == std::string::npos)
      throw std::logic_error("deck builder: cannot place the fragment in " + list_path);
    return text.replace(begin, end + 2 - begin, fragment);
  }

 private:
  // The list holding the last component of `path` (created if missing); `name` gets that component.
  Teuchos::ParameterList& parent(const std::string& path, std::string* name) {
    Teuchos::ParameterList* list = &deck_;
    size_t from = 0;
    for (size_t slash; (slash = path.find('/', from)) != std::string::npos; from = slash + 1)
      list = &list->sublist(path.substr(from, slash - from));
    *name = path.substr(from);
    if (name->empty()) throw std::logic_error("deck builder: no parameter name in \"" + path + "\"");
    return *list;
  }

  static std::string escaped(const std::string& raw) {
    std::string out;
    for (char c : raw) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
      }
    }
    return out;
  }

  static void append_xml(const Teuchos::ParameterList& list, const std::string& indent, std::string* text) {
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string name = escaped(list.name(it));
      const auto& entry = list.entry(it);
      if (entry.isList()) {
        *text += indent + "<ParameterList name=\"" + name + "\">\n";
        append_xml(list.sublist(list.name(it)), indent + "  ", text);
        *text += indent + "</ParameterList>\n";
        continue;
      }
      const auto& a = entry.getAny();
      std::string type, value;
      if (a.type() == typeid(int)) {
        type = "int", value = std::to_string(Teuchos::any_cast<int>(a));
      } else if (a.type() == typeid(double)) {
        char digits[32];
        std::snprintf(digits, sizeof(digits), "%.17g", Teuchos::any_cast<double>(a));
        type = "double", value = digits;
      } else if (a.type() == typeid(bool)) {
        type = "bool", value = Teuchos::any_cast<bool>(a) ? "true" : "false";
      } else {
        type = "string", value = escaped(Teuchos::any_cast<std::string>(a));
      }
      *text += indent + "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>\n";
    }
  }

  Teuchos::ParameterList deck_;
};

// The base of every test deck: a valid small 2D run (32 x 32 cells of the default gas at rest,
// to t = 0.01) that writes to test_output_path(name) and prints no progress lines.
inline DeckBuilder small_deck(const std::string& name) {
  DeckBuilder d{Teuchos::ParameterList("pbxshock")};
  d.set("Time/end_time", 0.01)
      .set("Mesh/cells_x", 32)
      .set("Mesh/cells_y", 32)
      .set("Output/directory", test_output_path(name))
      .set("Output/progress_every", 100000);
  return d;
}

}  // namespace testing_helpers
