#pragma once
// bodymodel::build: a recipe in, a body model out. Reads the recipe's digitizer files (the
// importers) and runs every stage (bodymodel/body_model.hpp). The `bodymodel` program, the
// Python module and a user's own code all build through this one call:
//
//   bodymodel::Recipe recipe = bodymodel::recipeFromInputs({"cast1/recipe.toml"});
//   bodymodel::BodyModel model = bodymodel::build(recipe);
//   const bodymodel::Mesh& tracking = model.low.mesh;  // 15 x 6 = 90 faces
//
// Writing files is separate: bodymodel::writeOutputs (bodymodel/exporters/outputs.hpp).
#include <filesystem>
#include <vector>

#include "bodymodel/body_model.hpp"
#include "bodymodel/recipe.hpp"

namespace bodymodel {

// The recipe that a list of inputs describes, as the command line takes them: at most one
// recipe (.toml), read as it is, plus digitizer files added to its input.files. Not yet
// validated, so that options can still be set on it.
Recipe recipeFromInputs(const std::vector<std::filesystem::path>& inputs);

// Validates the recipe, reads its files (stage "read") and runs the pipeline.
BodyModel build(const Recipe& recipe, const BuildOptions& options = {}, ProgressSink* progress = nullptr);

}  // namespace bodymodel
