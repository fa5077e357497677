// Human-readable listings of every deck parameter, from the same declarations the validator
// uses: plain text for `pbxshock --describe`, Markdown for docs/decks.md.
#pragma once
#include <ostream>

#include "input/param_spec.hpp"

namespace pbxshock {

void describe_text(const ListSpec& spec, std::ostream& os);
void describe_markdown(const ListSpec& spec, std::ostream& os);

}  // namespace pbxshock
