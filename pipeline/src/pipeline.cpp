#include "bodymodel/pipeline.hpp"

#include <chrono>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/recipe_reader.hpp"

namespace bodymodel {

Recipe recipeFromInputs(const std::vector<std::filesystem::path>& inputs) {
  Recipe recipe;
  std::vector<std::filesystem::path> files;
  bool haveRecipe = false;
  for (const auto& path : inputs) {
    if (path.extension() == ".toml") {
      if (haveRecipe) throwInputError({path.string(), 0, 0}, "a second recipe; expected at most one .toml among the inputs");
      recipe = readRecipeFile(path);
      haveRecipe = true;
    } else {
      files.push_back(path);
    }
  }
  for (const auto& f : files) recipe.input.files.push_back(f);
  if (!files.empty() && !recipe.origins.count("input.files")) recipe.origins["input.files"] = {"command line", 0, 0};
  return recipe;
}

BodyModel build(const Recipe& recipe, const BuildOptions& options, ProgressSink* progress) {
  validate(recipe);
  if (progress) progress->stageStarted("read");
  const auto start = std::chrono::steady_clock::now();
  DigitizedSession session = readSession(recipe.input);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress->stageFinished("read", ms);
  BodyModel model = buildBodyModel(std::move(session), recipe, options, progress);
  model.timings.insert(model.timings.begin(), {"read", ms});
  return model;
}

}  // namespace bodymodel
