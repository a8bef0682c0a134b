#include "bodymodel/pipeline.hpp"

#include <fmt/format.h>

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

namespace {

// A file the recipe names but the disk lacks: an input error at the recipe line that named it,
// with the path as it was looked for (relative paths are taken from the recipe's folder).
void requireNamedFilesExist(const Recipe& recipe) {
  const auto check = [&](const std::filesystem::path& file, const std::string& key) {
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) return;
    const auto origin = recipe.origins.find(key);
    if (origin == recipe.origins.end() || origin->second.file == "command line") return;  // the reader names the path
    throwInputError(origin->second, fmt::format("'{}' names {}, which does not exist (looked for {})", key, file.filename().string(),
                                                std::filesystem::absolute(file).lexically_normal().string()));
  };
  for (const auto& f : recipe.input.files) check(f, "input.files");
  if (recipe.photos.lateral) check(*recipe.photos.lateral, "photos.lateral");
  if (recipe.photos.dorsal) check(*recipe.photos.dorsal, "photos.dorsal");
}

}  // namespace

BodyModel build(const Recipe& recipe, const BuildOptions& options, ProgressSink* progress) {
  validate(recipe);
  requireNamedFilesExist(recipe);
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
