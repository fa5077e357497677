// Command-line overrides of deck parameters: `pbxshock DECK -s Path/name=value ...`.
// An override is put into the user's deck before validation, typed by the deck schema, so it
// is checked exactly like a value written in the deck (the same messages), and it appears in
// deck_defaulted.xml like any other value.
#pragma once
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"

namespace pbxshock {

// Applies "Path/to/name=value" to `user`. The value's type is the declared type of that
// parameter in `schema`; a path the schema does not know is set as a string, so that the
// validator reports it as an unknown name (with its suggestion). Throws InputError for an
// assignment without '=', an empty name, or a value that does not parse as the declared type.
void apply_override(Teuchos::ParameterList& user, const ListSpec& schema, const std::string& assignment);

}  // namespace pbxshock
