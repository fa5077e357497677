// Deck interface of the mesh (the Mesh sublist, read into a MeshSpec).
#pragma once
#include <Teuchos_ParameterList.hpp>

#include "input/param_spec.hpp"
#include "mesh/mesh.hpp"

namespace pbxshock {

ListSpec mesh_parameters();
MeshSpec read_mesh(const Teuchos::ParameterList& p);

}  // namespace pbxshock
