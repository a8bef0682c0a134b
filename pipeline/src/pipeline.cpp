#include "bodymodel/pipeline.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/recipe_reader.hpp"
#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/read_photo.hpp"
#include "bodymodel/photo/registration.hpp"
#include "bodymodel/photo/silhouette.hpp"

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

// The silhouette's accuracy, stated in pixels of the photo: the segmentation's target (its
// measured mean boundary error on rendered photos is 0.1 px; docs/photo.md).
constexpr double kSilhouetteAccuracyPx = 1.0;
constexpr double kLengthWarningFraction = 0.02;  // specimen and photo lengths differing by more: a warning

// Calibration, silhouette, registration and the correction's measurement against the lateral photo.
PhotoCorrection correctAgainstLateralPhoto(const std::filesystem::path& file, const Recipe& recipe, const CurveSet& curves,
                                           Warnings& warnings) {
  const std::string name = file.string();
  const photo::Image image = photo::readPhoto(file);
  photo::GridCalibrationOptions calibrationOptions;
  calibrationOptions.gridMm = recipe.photos.gridMm;
  const photo::GridCalibration calibration = photo::calibrateGrid(image, calibrationOptions);
  const photo::Silhouette silhouette = photo::findSilhouette(image, calibration);
  const double L = curves.bodyLengthMm;
  CorrectionOptions options;
  photo::RegistrationOptions registrationOptions;
  registrationOptions.anchorStartFraction = options.anchorStartFraction;
  registrationOptions.anchorEndFraction = options.anchorEndFraction;
  const photo::Registration registration =
      photo::registerLateralPhoto(lateralOutline(curves), L, silhouette.outlineMm, name, registrationOptions);
  photo::checkGridSpacing(name, recipe.photos.gridMm, registration.photoLengthMm, L);
  if (std::abs(registration.scale - 1.0) > kLengthWarningFraction)
    warnings.push_back({{name, 0, 0}, fmt::format("the fish is {:.2f} mm long on the photo and the specimen {:.2f} mm: they differ "
                                                  "by {:.1f} %, more than {:.0f} % (shrinkage of the cast, the wrong grid spacing, or "
                                                  "parallax); the photo is scaled to the specimen",
                                                  registration.photoLengthMm, L, 100.0 * (registration.scale - 1.0),
                                                  100.0 * kLengthWarningFraction)});
  PhotoCorrection c;
  c.photo = name;
  c.registrationScale = registration.scale;
  c.registrationRmsMm = registration.rmsMm;
  c.mirroredRmsMm = registration.mirroredRmsMm;
  c.photoLengthMm = registration.photoLengthMm;
  c.calibrationRmsMm = calibration.rmsMm;
  c.silhouetteAccuracyMm = kSilhouetteAccuracyPx / calibration.pxPerMm;
  options.photoToleranceMm = std::hypot(c.calibrationRmsMm, c.silhouetteAccuracyMm) / registration.scale;  // in model mm
  options.curveToleranceMm = recipe.curves.digitizerToleranceMm;
  c.correction = computeCorrection(curves, registration.outlineBody, options);
  for (const FairedCurve& s : curves.sections) c.table.push_back(c.correction.at(s.stationMm));
  return c;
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
  BuildOptions withPhoto = options;
  if (recipe.photos.lateral && !withPhoto.correctCurves)
    withPhoto.correctCurves = [&recipe](const CurveSet& curves, Warnings& warnings) {
      return correctAgainstLateralPhoto(*recipe.photos.lateral, recipe, curves, warnings);
    };
  BodyModel model = buildBodyModel(std::move(session), recipe, withPhoto, progress);
  model.timings.insert(model.timings.begin(), {"read", ms});
  return model;
}

}  // namespace bodymodel
