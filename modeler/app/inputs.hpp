#pragma once
// What `check` and `build` share: INPUT... (a recipe or digitizer files), the input options
// that override the recipe, and reading the session they name.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/recipe.hpp"

namespace bodymodel::app {

struct InputArguments {
  std::vector<std::string> inputs;       // recipe (.toml) and/or digitizer files
  std::optional<std::string> units;      // --units
  std::optional<std::string> up;         // --up
  std::optional<std::string> snout;      // --snout
  std::optional<double> digitizerMm;     // --digitizer-mm
  std::optional<double> railContactMm;   // --rail-contact-mm
  std::optional<std::string> photoLateral, photoDorsal;
  std::optional<double> gridMm;
};

// Adds INPUT... and the input options to a subcommand.
void addInputOptions(CLI::App& command, InputArguments& args);

// The recipe the arguments describe: the .toml among the inputs (at most one), with the other
// files added as inputs and the options applied on top.
Recipe resolveRecipe(const InputArguments& args);

// Reads every input file of the recipe into one session (mm).
DigitizedSession readSession(const Recipe& recipe);

}  // namespace bodymodel::app
