// Deck interface of the material (the Material sublist and its model sublists, read into a
// MaterialModel).
#pragma once
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "material/material.hpp"

namespace pbxshock {

ListSpec material_parameters();
// dim fixes the stress layout; end_time the Maxwell lumping; summary receives a log line.
// `path` names the list in error messages: "Material", or "Materials/<name>" for one of several.
MaterialModel read_material(const Teuchos::ParameterList& p, int dim, double end_time, std::string* summary,
                            const std::string& path = "Material");

}  // namespace pbxshock
