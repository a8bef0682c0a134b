#pragma once
// Reads a recipe (TOML). Every key is optional; docs/recipe.md lists them with defaults.
// Unknown keys and wrong types are input errors naming file:line.
#include <filesystem>
#include <istream>
#include <string>

#include "bodymodel/recipe.hpp"

namespace bodymodel {

// `sourceName` names the recipe in messages; relative input and photo paths are resolved
// against `baseFolder`.
Recipe readRecipe(std::istream& in, const std::string& sourceName, const std::filesystem::path& baseFolder);
Recipe readRecipeFile(const std::filesystem::path& path);

// "+z", "-y", "x" -> unit axis; "auto" -> empty. Anything else is an input error at `where`.
std::optional<Eigen::Vector3d> parseUpAxis(const std::string& text, const SourceLocation& where);
// "auto", "rail-start", "rail-end" -> SnoutEnd; anything else is an input error at `where`.
SnoutEnd parseSnoutEnd(const std::string& text, const SourceLocation& where);
// "15x6" -> {15, 6}
GridSize parseGridSize(const std::string& text, const SourceLocation& where);

}  // namespace bodymodel
