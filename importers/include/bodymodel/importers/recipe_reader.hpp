#pragma once
// Reads a recipe (TOML). Every key is optional; the keys are those of the option table
// (bodymodel/recipe_options.hpp), listed with their defaults in docs/recipe.md, plus
// [roles] (curve name -> role). Unknown keys and wrong types are input errors naming
// file:line:column; limits are checked by validate(recipe), which names the same place.
#include <filesystem>
#include <istream>
#include <string>

#include "bodymodel/recipe.hpp"
#include "bodymodel/recipe_options.hpp"

namespace bodymodel {

// `sourceName` names the recipe in messages; relative input and photo paths are resolved
// against `baseFolder`. The recipe is not validated yet: command-line options may follow.
Recipe readRecipe(std::istream& in, const std::string& sourceName, const std::filesystem::path& baseFolder);
Recipe readRecipeFile(const std::filesystem::path& path);

}  // namespace bodymodel
