#include "inputs.hpp"

#include <filesystem>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/recipe_reader.hpp"
#include "bodymodel/importers/units.hpp"

namespace bodymodel::app {

void addInputOptions(CLI::App& command, InputArguments& args) {
  command.add_option("INPUT", args.inputs, "a recipe (.toml) or digitizer files (.txt .csv .obj .igs .stp)")->required();
  command.add_option("--units", args.units, "units of the digitizer files: mm, cm or in (recipe: input.units, default mm)");
  command.add_option("--up", args.up, "digitizer axis that points dorsal: +z, -y, ... or auto (recipe: input.up)");
  command.add_option("--snout", args.snout, "which rail end is the snout: auto, rail-start or rail-end");
  command.add_option("--digitizer-mm", args.digitizerMm, "digitizer accuracy, mm: the fairing target (default 0.2)");
  command.add_option("--rail-contact-mm", args.railContactMm, "how close every section must come to both rails, mm (default 1)");
  command.add_option("--photo-lateral", args.photoLateral, "reference photo of the fresh animal, lateral view");
  command.add_option("--photo-dorsal", args.photoDorsal, "reference photo of the fresh animal, dorsal view");
  command.add_option("--grid-mm", args.gridMm, "spacing of the photo's grid, mm (default 10)");
}

Recipe resolveRecipe(const InputArguments& args) {
  Recipe recipe;
  std::vector<std::filesystem::path> files;
  bool haveRecipe = false;
  for (const std::string& input : args.inputs) {
    const std::filesystem::path path(input);
    if (path.extension() == ".toml") {
      if (haveRecipe) throwInputError({input, 0, 0}, "a second recipe; expected at most one .toml among the inputs");
      recipe = readRecipeFile(path);
      haveRecipe = true;
    } else {
      files.push_back(path);
    }
  }
  for (const auto& f : files) recipe.inputs.push_back(f);
  if (recipe.inputs.empty())
    throwInputError({recipe.file.string(), 0, 0}, "no digitizer files: expected input.files in the recipe or files on the command line");
  const SourceLocation cli{"command line", 0, 0};
  if (args.units) {
    unitScaleToMm(*args.units, cli);
    recipe.units = *args.units;
  }
  if (args.up) recipe.up = parseUpAxis(*args.up, cli);
  if (args.snout) recipe.snout = parseSnoutEnd(*args.snout, cli);
  if (args.digitizerMm) recipe.digitizerMm = *args.digitizerMm;
  if (args.railContactMm) recipe.railContactMm = *args.railContactMm;
  if (args.photoLateral) recipe.photoLateral = *args.photoLateral;
  if (args.photoDorsal) recipe.photoDorsal = *args.photoDorsal;
  if (args.gridMm) recipe.gridMm = *args.gridMm;
  for (double v : {recipe.digitizerMm, recipe.railContactMm, recipe.gridMm})
    if (!(v > 0)) throwInputError(cli, "tolerances and grid spacing must be positive numbers");
  return recipe;
}

DigitizedSession readSession(const Recipe& recipe) {
  ImportOptions options;
  options.scaleToMm = unitScaleToMm(recipe.units, {recipe.file.string(), 0, 0});
  DigitizedSession all;
  for (const auto& path : recipe.inputs) {
    DigitizedSession one = readDigitizerFile(path, options);
    for (auto& c : one.curves) all.curves.push_back(std::move(c));
    for (auto& w : one.warnings) all.warnings.push_back(std::move(w));
  }
  return all;
}

}  // namespace bodymodel::app
