#include "bodymodel/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <optional>

#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/importers/recipe_reader.hpp"
#include "bodymodel/parallel.hpp"
#include "bodymodel/photo/correction_figure.hpp"
#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/parallax.hpp"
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

// A 2-D point through a homogeneous 2-D transform.
Eigen::Vector2d transformed(const Eigen::Matrix3d& t, const Eigen::Vector2d& p) { return (t * p.homogeneous()).hnormalized(); }

std::vector<Eigen::Vector2d> transformed(const Eigen::Matrix3d& t, const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(transformed(t, p));
  return out;
}

// The height of the model's outline above the photo's grid along its body axis (registration
// placed it): the fish lies level on its side, resting on its widest part, so its mid-plane,
// where the rails lie, is its largest half-width (the sections' largest |y|) above the grid
// everywhere.
photo::WidthProfile outlineHeightOnTheGrid(const CurveSet& curves, const photo::Registration& registration) {
  const Eigen::Matrix3d bodyToGrid = registration.gridToBody.inverse();
  const double L = curves.bodyLengthMm, s = registration.scale;
  double largest = 0.0;
  for (const FairedCurve& section : curves.sections) {
    if (section.curve.IsNull()) continue;
    constexpr int kSamples = 128;
    const double t0 = section.curve->FirstParameter(), t1 = section.curve->LastParameter();
    for (int i = 0; i < kSamples; ++i) largest = std::max(largest, std::abs(section.curve->Value(t0 + (t1 - t0) * i / kSamples).Y()));
  }
  photo::WidthProfile profile;
  profile.snoutMm = transformed(bodyToGrid, Eigen::Vector2d(0.0, 0.0));
  profile.tailMm = transformed(bodyToGrid, Eigen::Vector2d(L, 0.0));
  profile.alongMm = {0.0, L * s};
  profile.halfWidthMm = {largest * s, largest * s};
  return profile;
}

// The lateral photo's own stages, which need no curves (they run beside the reading of the
// session and the curve stage): reading, the grid's calibration and the silhouette.
struct LateralPhotoView {
  photo::Image image;
  photo::GridCalibration calibration;
  photo::Silhouette silhouette;
};

LateralPhotoView viewLateralPhoto(const std::filesystem::path& file, const Recipe& recipe, std::launch launch) {
  LateralPhotoView view;
  view.image = photo::readPhoto(file);
  photo::GridCalibrationOptions calibrationOptions;
  calibrationOptions.gridMm = recipe.photos.gridMm;
  calibrationOptions.threads = launch == std::launch::async ? 2 : 1;
  // Both start from the photo levelled to its paper, once. The silhouette in pixels needs no
  // grid: it is found beside the calibration, then the points on grid lines are left out and
  // the rest mapped to mm (photo::findSilhouette's steps). (When the calibration throws, the
  // future waits for its task as it goes, before `levelled` and `view` do.)
  const photo::LevelledPhoto levelled = photo::levelToPaper(view.image);
  std::future<photo::Silhouette> pixels = std::async(launch, [&view, &levelled] { return photo::findSilhouettePx(view.image, levelled); });
  view.calibration = photo::calibrateGrid(view.image, levelled, calibrationOptions);
  view.silhouette = photo::onTheGrid(pixels.get(), view.image, view.calibration);
  return view;
}

// What correction.png is drawn from: the photo with the model's lateral outline before and
// after the correction, drawn where the camera sees it (back through the parallax when that was
// corrected). It is drawn beside the sweep and the meshes.
struct FigureInputs {
  CurveSet curves;  // before the correction
  PhotoCorrection correction;
  photo::Registration registration;
  std::optional<photo::WidthProfile> profile;
  photo::ParallaxOptions parallax;
};

std::string correctionFigure(const LateralPhotoView& view, const FigureInputs& f) {
  CurveSet after = f.curves;
  if (f.correction.applied) applyCorrection(after, f.correction.correction);
  const Eigen::Matrix3d bodyToGrid = f.registration.gridToBody.inverse();
  auto onPhoto = [&](const CurveSet& set) {
    std::vector<Eigen::Vector2d> grid = transformed(bodyToGrid, lateralOutline(set));
    return f.profile ? photo::applyParallax(grid, view.calibration, *f.profile, f.parallax) : grid;
  };
  return photo::renderCorrectionFigure(view.image, view.calibration, view.silhouette.outlinePx, onPhoto(f.curves), onPhoto(after))
      .png;
}

// What every photo's correction reports of its registration, calibration and silhouette, and
// the recipe's camera; the grid spacing checked against the body length, and a warning when the
// lengths differ by more than kLengthWarningFraction. Sets the options' tolerances (model mm).
template <class Correction>
void recordRegistration(Correction& c, CorrectionOptions& options, const std::string& name, const char* photoWord,
                        const Recipe& recipe, const photo::Registration& registration, const photo::GridCalibration& calibration,
                        double L, Warnings& warnings) {
  photo::checkGridSpacing(name, recipe.photos.gridMm, registration.photoLengthMm, L);
  if (std::abs(registration.scale - 1.0) > kLengthWarningFraction)
    warnings.push_back({{name, 0, 0}, fmt::format("the fish is {:.2f} mm long on the {} and the specimen {:.2f} mm: they differ "
                                                  "by {:.1f} %, more than {:.0f} % (shrinkage of the cast, the wrong grid spacing, or "
                                                  "parallax); the photo is scaled to the specimen",
                                                  registration.photoLengthMm, photoWord, L, 100.0 * (registration.scale - 1.0),
                                                  100.0 * kLengthWarningFraction)});
  c.photo = name;
  c.registrationScale = registration.scale;
  c.registrationRmsMm = registration.rmsMm;
  c.mirroredRmsMm = registration.mirroredRmsMm;
  c.photoLengthMm = registration.photoLengthMm;
  c.calibrationRmsMm = calibration.rmsMm;
  c.silhouetteAccuracyMm = kSilhouetteAccuracyPx / calibration.pxPerMm;
  options.photoToleranceMm = std::hypot(c.calibrationRmsMm, c.silhouetteAccuracyMm) / registration.scale;
  options.curveToleranceMm = recipe.curves.digitizerToleranceMm;
  c.cameraHeightMm = recipe.photos.cameraHeightMm;
  c.liftMm = recipe.photos.liftMm;
  c.applied = recipe.photos.correct;
}

// The lateral photo's placement is held on the dorsal edge from the head to this fraction of the
// length, the head and the front of the trunk: a cast's bend is smooth where it starts (no kink),
// so the trunk's front departs from the head's line by a small share of the bend, and the
// longer lever halves the pitch error the digitizer's noise on the short head gives
// (docs/photo.md, "The placement's span"). The top photo keeps the head's span (a width change
// starts in the head).
constexpr double kLateralAnchorEndFraction = 0.40;

// Registration against the photo's silhouette and the correction's measurement; `figure` gets
// what the before/after figure needs.
PhotoCorrection correctAgainstLateralPhoto(const LateralPhotoView& view, const std::string& name, const Recipe& recipe,
                                           const CurveSet& curves, Warnings& warnings, FigureInputs& figure) {
  const photo::GridCalibration& calibration = view.calibration;
  const photo::Silhouette& silhouette = view.silhouette;
  const double L = curves.bodyLengthMm;
  CorrectionOptions options;
  options.anchorEndFraction = kLateralAnchorEndFraction;  // the registration's and the tolerance's
  photo::RegistrationOptions registrationOptions;
  registrationOptions.anchorStartFraction = options.anchorStartFraction;
  registrationOptions.anchorEndFraction = options.anchorEndFraction;
  const std::vector<Eigen::Vector2d> modelOutline = lateralOutline(curves);
  photo::Registration registration = photo::registerLateralPhoto(modelOutline, L, silhouette.outlineMm, name, registrationOptions);
  // Parallax: the outline seen on the photo lies above the grid (half the fish's width, plus
  // its lift); with the camera's height it is moved to the rails' plane and registered again.
  std::optional<photo::WidthProfile> profile;
  photo::ParallaxOptions parallax;
  if (recipe.photos.cameraHeightMm) {
    parallax.cameraHeightMm = *recipe.photos.cameraHeightMm;
    parallax.liftMm = recipe.photos.liftMm;
    profile = outlineHeightOnTheGrid(curves, registration);
    const auto railPlane = photo::correctParallax(silhouette.outlineMm, calibration, *profile, parallax);
    registration = photo::registerLateralPhoto(modelOutline, L, railPlane, name, registrationOptions);
  }
  PhotoCorrection c;
  recordRegistration(c, options, name, "photo", recipe, registration, calibration, L, warnings);
  c.gridToBody = registration.gridToBody;
  c.correction = computeCorrection(curves, registration.outlineBody, options);
  for (const FairedCurve& s : curves.sections) c.table.push_back(c.correction.at(s.stationMm));
  figure = {curves, c, registration, profile, parallax};
  return c;
}

// The height of the model's top outline above the grid along its body axis (registration placed
// it): the fish rests on its belly, so its outline seen from above, its widest point at each x,
// lies that point's height above the ventral edge over the grid.
photo::WidthProfile topOutlineHeightOnTheGrid(const CurveSet& curves, const photo::Registration& registration) {
  const Eigen::Matrix3d bodyToGrid = registration.gridToBody.inverse();
  const double L = curves.bodyLengthMm, s = registration.scale;
  const WidestHeights heights = widestPointHeights(curves);
  photo::WidthProfile profile;
  profile.snoutMm = transformed(bodyToGrid, Eigen::Vector2d(0.0, 0.0));
  profile.tailMm = transformed(bodyToGrid, Eigen::Vector2d(L, 0.0));
  for (std::size_t i = 0; i < heights.xMm.size(); ++i) {
    profile.alongMm.push_back(heights.xMm[i] * s);
    profile.halfWidthMm.push_back(heights.heightMm[i] * s);
  }
  return profile;
}

// A top photo whose registration needs more than this RMS, or a scale this far from the
// specimen's, does not show the fish's top view (a side photo given as the top one, another
// fish): a warning, and its correction is not applied.
constexpr double kTopOutlineMismatchMm = 1.5;
constexpr double kTopOutlineMismatchScale = 0.1;
constexpr double kNarrowTailFactor = 1.2;       // the tail narrower than this × the grid lines' opening is left out
constexpr int kDorsalRegistrationPasses = 2;    // registrations against the corrected model
constexpr double kNarrowTailMarginMm = 2.0;     // measured up to this far before the cut

// Calibration, silhouette, registration and the correction's measurement against the top photo,
// on the curves as the lateral correction left them.
DorsalPhotoCorrection correctAgainstDorsalPhoto(const std::filesystem::path& file, const Recipe& recipe, const CurveSet& curves,
                                                Warnings& warnings, int threads) {
  const std::string name = file.string();
  const photo::Image image = photo::readPhoto(file);
  photo::GridCalibrationOptions calibrationOptions;
  calibrationOptions.gridMm = recipe.photos.gridMm;
  calibrationOptions.threads = threads;
  const photo::LevelledPhoto levelled = photo::levelToPaper(image);
  const photo::GridCalibration calibration = photo::calibrateGrid(image, levelled, calibrationOptions);
  const photo::Silhouette silhouette = photo::findSilhouette(image, levelled, calibration);
  const double L = curves.bodyLengthMm;
  CorrectionOptions options;
  // The top photo's bridged edges are measured: its sides run along the grid lines for long
  // stretches, and not measuring them there lost the width change (docs/photo.md).
  options.maxBridgeMm = std::numeric_limits<double>::infinity();
  photo::RegistrationOptions registrationOptions;
  registrationOptions.anchorStartFraction = options.anchorStartFraction;
  registrationOptions.anchorEndFraction = options.anchorEndFraction;
  // The photo is compared with what was digitized: behind the last section the sweep's width is
  // a guess from the last sections' trend (docs/sweep.md), which the cast's own width change
  // there would make (a trunk widened 18 % narrowed the stout's tail, and pulled the photo's
  // scale to 1.0068), so the registration and the measurement carry the last section instead.
  SweepOptions sweep = recipe.sweep;
  sweep.tailWidthTrend = false;
  // The silhouette loses a tail thinner than the grid lines' opening: the model's projection is
  // registered without it (with its length), and the photo's length is measured the same way.
  const double narrowMm = kNarrowTailFactor * photo::SilhouetteOptions{}.maxLineWidthPx / calibration.pxPerMm;
  // Both are cut where the model narrows below that: the photo's outline where a first
  // registration puts that station.
  double measureToMm = L;
  auto registerOn = [&](const std::vector<Eigen::Vector2d>& projection, const std::vector<Eigen::Vector2d>& photoOutline) {
    const std::vector<Eigen::Vector2d> clipped = withoutNarrowTail(projection, narrowMm);
    double length = 0.0;
    for (const auto& p : clipped) length = std::max(length, p.x());
    measureToMm = length - kNarrowTailMarginMm;
    const photo::Registration first = photo::registerDorsalPhoto(clipped, length, photoOutline, name, registrationOptions);
    std::vector<Eigen::Vector2d> photoClipped;
    for (std::size_t i = 0; i < photoOutline.size(); ++i)
      if (first.outlineBody[i].x() <= length) photoClipped.push_back(photoOutline[i]);
    photo::Registration r = photo::registerDorsalPhoto(clipped, length, photoClipped, name, registrationOptions);
    r.outlineBody = transformed(r.gridToBody, photoOutline);
    return r;
  };
  const std::vector<Eigen::Vector2d> modelOutline = dorsalProjection(curves, sweep);
  photo::Registration registration = registerOn(modelOutline, silhouette.outlineMm);
  std::optional<photo::WidthProfile> profile;
  photo::ParallaxOptions parallax;
  std::vector<Eigen::Vector2d> outlinePlane = silhouette.outlineMm;
  if (recipe.photos.cameraHeightMm) {
    parallax.cameraHeightMm = *recipe.photos.cameraHeightMm;
    parallax.liftMm = recipe.photos.liftMm;
    profile = topOutlineHeightOnTheGrid(curves, registration);
    outlinePlane = photo::correctParallax(silhouette.outlineMm, calibration, *profile, parallax);
    registration = registerOn(modelOutline, outlinePlane);
  }
  // A bend or a width change over most of the body pulls the similarity (its scale by up to
  // 1.5 %): the photo is registered again to the model as the first correction corrects it,
  // which has the photo's shape, and the correction measured again from that placement.
  options.photoToleranceMm = std::hypot(calibration.rmsMm, kSilhouetteAccuracyPx / calibration.pxPerMm) / registration.scale;
  options.curveToleranceMm = recipe.curves.digitizerToleranceMm;
  for (int pass = 0; pass < kDorsalRegistrationPasses; ++pass) {
    const WidthCorrection first = computeWidthCorrection(curves, registration.outlineBody, options, sweep, measureToMm);
    if (!first.any()) break;
    CurveSet corrected = curves;
    applyWidthCorrection(corrected, first);
    registration = registerOn(dorsalProjection(corrected, sweep), outlinePlane);
    options.photoToleranceMm = std::hypot(calibration.rmsMm, kSilhouetteAccuracyPx / calibration.pxPerMm) / registration.scale;
  }
  DorsalPhotoCorrection c;
  recordRegistration(c, options, name, "top photo", recipe, registration, calibration, L, warnings);
  c.correction = computeWidthCorrection(curves, registration.outlineBody, options, sweep, measureToMm);
  if (registration.rmsMm > kTopOutlineMismatchMm || std::abs(registration.scale - 1.0) > kTopOutlineMismatchScale) {
    warnings.push_back({{name, 0, 0}, fmt::format("the top photo's outline does not match the model's top view: it registers with "
                                                  "{:.2f} mm RMS (at most {:.1f} mm expected) at a scale of {:.3f} photo mm per model "
                                                  "mm (within {:.0f} % of 1 expected); a side photo given as the top one, or another "
                                                  "fish? Its correction of up to {:.2f} mm is not applied",
                                                  registration.rmsMm, kTopOutlineMismatchMm, registration.scale,
                                                  100.0 * kTopOutlineMismatchScale, c.correction.maxMoveMm)});
    for (WidthStation& s : c.correction.profile) s.rightMm = s.leftMm = s.midlineOffsetMm = s.tiltDeg = 0.0, s.widthScale = 1.0, s.applied = false;
    c.correction.maxMoveMm = c.correction.maxTiltDeg = 0.0;
  }
  for (const FairedCurve& s : curves.sections) c.table.push_back(c.correction.at(s.stationMm));
  {
    CurveSet after = curves;
    if (c.applied) applyWidthCorrection(after, c.correction);
    const Eigen::Matrix3d bodyToGrid = registration.gridToBody.inverse();
    auto onPhoto = [&](const CurveSet& set) {
      std::vector<Eigen::Vector2d> grid = transformed(bodyToGrid, dorsalProjection(set, recipe.sweep));  // as built
      return profile ? photo::applyParallax(grid, calibration, *profile, parallax) : grid;
    };
    c.figurePng = photo::renderCorrectionFigure(image, calibration, silhouette.outlinePx, onPhoto(curves), onPhoto(after)).png;
  }
  return c;
}

}  // namespace

BodyModel build(const Recipe& recipe, const BuildOptions& options, ProgressSink* progress) {
  validate(recipe);
  requireNamedFilesExist(recipe);
  // With a second thread, the photo's own stages run beside the session's reading and the
  // curve stage, and the before/after figure beside the sweep and the meshes. (Declared before
  // the futures, which wait for their tasks when they go: the tasks use them.)
  const std::launch launch = resolveThreads(options.threads) > 1 ? std::launch::async : std::launch::deferred;
  std::optional<LateralPhotoView> view;
  FigureInputs figureInputs;
  double figureMs = 0.0;
  std::future<LateralPhotoView> viewTask;
  std::future<std::string> figureTask;
  BuildOptions withPhoto = options;
  if (recipe.photos.lateral && !withPhoto.correctCurves) {
    viewTask = std::async(launch, [&recipe, launch] { return viewLateralPhoto(*recipe.photos.lateral, recipe, launch); });
    withPhoto.correctCurves = [&](const CurveSet& curves, Warnings& warnings) {
      view = viewTask.get();
      PhotoCorrection c = correctAgainstLateralPhoto(*view, recipe.photos.lateral->string(), recipe, curves, warnings, figureInputs);
      figureTask = std::async(launch, [&] {
        const auto begin = std::chrono::steady_clock::now();
        std::string png = correctionFigure(*view, figureInputs);
        figureMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
        return png;
      });
      return c;
    };
  }
  if (recipe.photos.dorsal && !withPhoto.correctCurvesDorsal)
    withPhoto.correctCurvesDorsal = [&recipe, launch](const CurveSet& curves, Warnings& warnings) {
      return correctAgainstDorsalPhoto(*recipe.photos.dorsal, recipe, curves, warnings, launch == std::launch::async ? 2 : 1);
    };
  if (progress) progress->stageStarted("read");
  const auto start = std::chrono::steady_clock::now();
  DigitizedSession session = readSession(recipe.input);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress->stageFinished("read", ms);
  BodyModel model = buildBodyModel(std::move(session), recipe, withPhoto, progress);
  model.timings.insert(model.timings.begin(), {"read", ms});
  if (figureTask.valid() && model.correction) {
    model.correction->figurePng = figureTask.get();
    const auto after = std::find_if(model.timings.begin(), model.timings.end(), [](const StageTiming& t) { return t.stage == "correction"; });
    model.timings.insert(after == model.timings.end() ? after : after + 1, {"correction figure", figureMs});
  }
  return model;
}

}  // namespace bodymodel
