// Deck interface of the numerical scheme's constants (the Numerics sublist, read into the
// flux kernel's SchemeParams).
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "flux/split_flux_divergence.hpp"
#include "input/param_spec.hpp"

namespace pbxshock {

ListSpec numerics_parameters();
SchemeParams read_numerics(const Teuchos::ParameterList& p);

}  // namespace pbxshock
