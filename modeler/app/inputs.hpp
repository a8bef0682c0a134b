#pragma once
// What `check` and `build` share: INPUT... (a recipe or digitizer files) and one
// command-line option for every option of the recipe table that has a flag, which override
// the recipe.
#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bodymodel/recipe.hpp"
#include "bodymodel/recipe_options.hpp"

namespace bodymodel::app {

struct InputArguments {
  std::vector<std::string> inputs;                                // recipe (.toml) and/or digitizer files
  std::vector<std::pair<const RecipeOption*, CLI::Option*>> options;  // the recipe options on this command
};

// Adds INPUT... and the recipe options to a subcommand; each option's help names its
// recipe key and its default.
void addInputOptions(CLI::App& command, InputArguments& args);

// The recipe the arguments describe (bodymodel::recipeFromInputs), with the options given on
// the command line set on top, validated.
Recipe resolveRecipe(const InputArguments& args);

}  // namespace bodymodel::app
