// Validation of a user's deck against the declared ListSpec, before any value is read.
// Returns the fully defaulted list (in declaration order). The first problem found is thrown
// as one InputError line: the parameter's path, what was given, and what is allowed.
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"

namespace pbxshock {

Teuchos::ParameterList validate_and_default(const Teuchos::ParameterList& user, const ListSpec& spec,
                                            const std::string& path = "");

}  // namespace pbxshock
