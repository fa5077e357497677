// Deck validation: unknown names (with the nearest valid name suggested), wrong kinds
// (a value where a list belongs and back), wrong types, numbers out of range, unknown choices.
#include "input/validate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace pbxshock {

namespace {

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "/" + name; }

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string unknown_name_message(const std::string& where, const std::string& name, const ListSpec& spec) {
  std::vector<std::string> names;
  for (const auto& p : spec.params) names.push_back(p.name);
  for (const auto& s : spec.sublists) names.push_back(s.name);
  std::string msg = join(where, name) + ": unknown parameter";
  if (!names.empty()) {
    const auto best = std::min_element(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
      return edit_distance(name, a) < edit_distance(name, b);
    });
    if (edit_distance(name, *best) <= 3) msg += " (did you mean \"" + *best + "\"?)";
    msg += "; valid names in " + (where.empty() ? std::string("the deck") : where) + ": ";
    for (size_t n = 0; n < names.size(); ++n) msg += (n ? ", " : "") + names[n];
  }
  return msg;
}

std::string given_text(const Teuchos::ParameterEntry& e) {
  std::ostringstream s;
  const auto& a = e.getAny();
  if (a.type() == typeid(std::string)) s << "string \"" << Teuchos::any_cast<std::string>(a) << "\"";
  else if (a.type() == typeid(int)) s << "int " << Teuchos::any_cast<int>(a);
  else if (a.type() == typeid(double)) s << "double " << Teuchos::any_cast<double>(a);
  else if (a.type() == typeid(bool)) s << "bool " << (Teuchos::any_cast<bool>(a) ? "true" : "false");
  else s << a.typeName();
  return s.str();
}

void check_range(const ParamSpec& p, const std::string& here, double v, const std::string& shown) {
  // "inf" and "nan" parse as doubles, but no parameter means them (not even an unbounded one).
  if (!std::isfinite(v)) throw InputError(here + ": " + shown + " is not a finite number; allowed: " + p.allowed_text());
  const bool low = p.min_exclusive ? !(v > p.min) : !(v >= p.min);
  const bool high = p.max_exclusive ? !(v < p.max) : !(v <= p.max);
  if (low || high) throw InputError(here + ": " + shown + " is out of range; allowed: " + p.allowed_text());
}

void set_validated(const ParamSpec& p, const std::string& here, const Teuchos::ParameterEntry& e,
                   Teuchos::ParameterList& out) {
  const auto& a = e.getAny();
  const std::string wrong = here + ": expected " + type_name(p.type) + ", given " + given_text(e) +
                            "; allowed: " + p.allowed_text();
  switch (p.type) {
    case ParamType::integer: {
      if (a.type() != typeid(int)) throw InputError(wrong);
      const int v = Teuchos::any_cast<int>(a);
      check_range(p, here, v, std::to_string(v));
      out.set(p.name, v, p.doc);
      break;
    }
    case ParamType::real: {
      double v;
      if (a.type() == typeid(double)) v = Teuchos::any_cast<double>(a);
      else if (a.type() == typeid(int)) v = Teuchos::any_cast<int>(a);  // "1" is a fine double
      else throw InputError(wrong);
      check_range(p, here, v, number_text(v));
      out.set(p.name, v, p.doc);
      break;
    }
    case ParamType::string: {
      if (a.type() != typeid(std::string)) throw InputError(wrong);
      const auto v = Teuchos::any_cast<std::string>(a);
      if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), v) == p.choices.end())
        throw InputError(here + ": \"" + v + "\" is not a valid choice; allowed: " + p.allowed_text());
      out.set(p.name, v, p.doc);
      break;
    }
    case ParamType::boolean:
      if (a.type() != typeid(bool)) throw InputError(wrong);
      out.set(p.name, Teuchos::any_cast<bool>(a), p.doc);
      break;
  }
}

void set_default(const ParamSpec& p, Teuchos::ParameterList& out) {
  switch (p.type) {
    case ParamType::integer: out.set(p.name, int(p.default_number), p.doc); break;
    case ParamType::real: out.set(p.name, p.default_number, p.doc); break;
    case ParamType::string: out.set(p.name, p.default_string, p.doc); break;
    case ParamType::boolean: out.set(p.name, p.default_bool, p.doc); break;
  }
}

}  // namespace

Teuchos::ParameterList validate_and_default(const Teuchos::ParameterList& user, const ListSpec& spec,
                                            const std::string& path) {
  // 1. Everything the user wrote must be declared.
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    const auto& entry = user.entry(it);
    const std::string here = join(path, name);
    const bool is_param = std::any_of(spec.params.begin(), spec.params.end(), [&](const ParamSpec& p) { return p.name == name; });
    const bool is_list = std::any_of(spec.sublists.begin(), spec.sublists.end(), [&](const ListSpec& s) { return s.name == name; });
    if (is_param && entry.isList()) throw InputError(here + ": is a parameter, but a <ParameterList> was given");
    if (is_list && !entry.isList()) throw InputError(here + ": is a <ParameterList>, but a single <Parameter> was given");
    if (!is_param && !is_list && !(spec.item && entry.isList())) throw InputError(unknown_name_message(path, name, spec));
  }
  // 2. Declared parameters, then declared sublists, then free-named items, each validated.
  Teuchos::ParameterList out(spec.name);
  for (const auto& p : spec.params) {
    if (user.isParameter(p.name)) set_validated(p, join(path, p.name), user.getEntry(p.name), out);
    else set_default(p, out);
  }
  const Teuchos::ParameterList empty;
  for (const auto& s : spec.sublists) {
    const auto& given = user.isSublist(s.name) ? user.sublist(s.name) : empty;
    out.set(s.name, validate_and_default(given, s, join(path, s.name)));
  }
  if (spec.item)
    for (auto it = user.begin(); it != user.end(); ++it) {
      const std::string& name = user.name(it);
      if (!user.entry(it).isList() || out.isSublist(name)) continue;
      out.set(name, validate_and_default(user.sublist(name), *spec.item, join(path, name)));
    }
  return out;
}

}  // namespace pbxshock
