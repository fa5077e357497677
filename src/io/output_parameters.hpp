// Deck interface of the outputs (the Output and Probes sublists, read into an OutputConfig).
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "io/output_config.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

// Both sublists, as the two sublists of an unnamed list (deck_schema adds them one by one).
ListSpec output_parameters();
// The mesh bounds the probe lines.
OutputConfig read_output(const Teuchos::ParameterList& out, const Teuchos::ParameterList& probes, const MeshSpec& mesh);

}  // namespace pbxshock
