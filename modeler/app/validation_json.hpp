#pragma once
// JSON of a mesh validation, shared by `inspect --json` and the manifest of `build`.
#include <nlohmann/json.hpp>
#include <string>

#include "bodymodel/mesh_validation.hpp"

namespace bodymodel::app {

std::string orientationName(const MeshValidation& v);
nlohmann::ordered_json validationJson(const MeshValidation& v);

}  // namespace bodymodel::app
