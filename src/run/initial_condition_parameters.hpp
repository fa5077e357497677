// Deck interface of the initial conditions (the Initial Condition sublist, read into the
// kernels' InitialCondition).
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "ic/initial_states.hpp"
#include "input/param_spec.hpp"
#include "material/material.hpp"

namespace pbxshock {

ListSpec initial_condition_parameters();
// The material checks that the states are inside its EOS's domain; dim which directions exist.
// `path` names the list in error messages ("Initial Condition", or a material's own).
InitialCondition read_initial_condition(const Teuchos::ParameterList& p, const MaterialModel& material, int dim,
                                        const std::string& path = "Initial Condition");

}  // namespace pbxshock
