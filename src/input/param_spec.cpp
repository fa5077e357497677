// Builders and text forms of parameter declarations.
#include "input/param_spec.hpp"

#include <cmath>
#include <sstream>

namespace pbxshock {

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::integer: return "int";
    case ParamType::real: return "double";
    case ParamType::string: return "string";
    case ParamType::boolean: return "bool";
  }
  return "?";
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string ParamSpec::default_text() const {
  switch (type) {
    case ParamType::integer: return std::to_string(long(default_number));
    case ParamType::real: return number_text(default_number);
    case ParamType::string: return default_string;
    case ParamType::boolean: return default_bool ? "true" : "false";
  }
  return "";
}

std::string ParamSpec::allowed_text() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (size_t n = 0; n < choices.size(); ++n) s += (n ? ", " : "") + choices[n];
    return s;
  }
  if (type == ParamType::boolean) return "true or false";
  if (type == ParamType::string) return "any text";
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (!has_min && !has_max) return std::string("any ") + type_name(type);
  std::string s = std::string(type_name(type)) + " in ";
  s += has_min ? (min_exclusive ? "(" : "[") + number_text(min) : "(-inf";
  s += ", ";
  s += has_max ? number_text(max) + (max_exclusive ? ")" : "]") : "inf)";
  return s;
}

namespace {
ParamSpec declared(const std::string& name, ParamType type, const std::string& doc) {
  ParamSpec p;
  p.name = name;
  p.type = type;
  p.doc = doc;
  return p;
}
}  // namespace

ListSpec& ListSpec::real(const std::string& n, double def, const std::string& unit, const std::string& doc,
                         double min, double max, bool min_exclusive, bool max_exclusive) {
  ParamSpec p = declared(n, ParamType::real, doc);
  p.unit = unit;
  p.default_number = def;
  p.min = min;
  p.max = max;
  p.min_exclusive = min_exclusive;
  p.max_exclusive = max_exclusive;
  params.push_back(p);
  return *this;
}

ListSpec& ListSpec::integer(const std::string& n, long def, const std::string& doc, long min, long max) {
  ParamSpec p = declared(n, ParamType::integer, doc);
  p.default_number = double(def);
  p.min = double(min);
  p.max = double(max);
  params.push_back(p);
  return *this;
}

ListSpec& ListSpec::choice(const std::string& n, const std::string& def, const std::vector<std::string>& ch,
                           const std::string& doc) {
  ParamSpec p = declared(n, ParamType::string, doc);
  p.default_string = def;
  p.choices = ch;
  params.push_back(p);
  return *this;
}

ListSpec& ListSpec::text(const std::string& n, const std::string& def, const std::string& doc) {
  ParamSpec p = declared(n, ParamType::string, doc);
  p.default_string = def;
  params.push_back(p);
  return *this;
}

ListSpec& ListSpec::flag(const std::string& n, bool def, const std::string& doc) {
  ParamSpec p = declared(n, ParamType::boolean, doc);
  p.default_bool = def;
  params.push_back(p);
  return *this;
}

}  // namespace pbxshock
