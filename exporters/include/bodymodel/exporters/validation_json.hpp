#pragma once
// JSON of a mesh validation, shared by `inspect --json` and manifest.json.
#include <nlohmann/json.hpp>
#include <string>

#include "bodymodel/mesh_validation.hpp"

namespace bodymodel {

std::string orientationName(const MeshValidation& v);
nlohmann::ordered_json validationJson(const MeshValidation& v);

}  // namespace bodymodel
