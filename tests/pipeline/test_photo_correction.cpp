// The correction against the lateral photo, end to end through bodymodel::build: simulated
// casts of two species, bent and distended, each with its photo of the undistorted fish; the
// corrected print surface against the truth, beside the uncorrected and the undistorted cast's.
//
// The default suite runs 4 casts; the CTest label `correction` runs 12 (the test
// PhotoCorrection.DISABLED_TwelveCastsOfTwoSpecies, about two minutes).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/simulate/random.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "realdata/fidelity.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

struct CastCase {
  std::string species;
  std::uint64_t seed;
  double bendMm;      // tail displacement
  double distension;  // fraction of body height
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-correction-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A simulated cast, its photo (of the undistorted fish) and a recipe in `dir`.
struct WrittenCast {
  SimulatedCast cast;
  fs::path recipe;
  Eigen::Matrix3d bodyToGrid = Eigen::Matrix3d::Identity();  // where the photo shows the fish (its truth)
};

// `cameraHeightMm` > 0: the photo is taken from that height (with its parallax), and the recipe
// says so when `recipeKnowsCamera`.
WrittenCast writeCast(const SimulateOptions& o, const fs::path& dir, bool correct = true, bool mirrorPhoto = false,
                      double recipeGridMm = 10.0, double cameraHeightMm = 0.0, bool recipeKnowsCamera = true) {
  WrittenCast w{simulateCast(o), dir / "recipe.toml"};
  writeMicroScribeText(w.cast.session, dir / "session.txt", {3, true, false});
  PhotoRenderOptions photoOptions;
  photoOptions.seed = o.seed;
  photoOptions.cameraHeightMm = cameraHeightMm;
  fitGridToBody(photoOptions, w.cast.body);
  LateralPhoto photo = renderLateralPhoto(ParametricBody(w.cast.body), photoOptions);
  w.bodyToGrid = photo.bodyToGrid;
  if (mirrorPhoto)  // the other side of the fish: the image flipped left to right
    for (int r = 0; r < photo.height; ++r)
      std::reverse(photo.samples.begin() + static_cast<std::ptrdiff_t>(r) * photo.width * photo.channels,
                   photo.samples.begin() + static_cast<std::ptrdiff_t>(r + 1) * photo.width * photo.channels);
  writePng(photo, dir / "photo-lateral.png");
  std::ofstream(w.recipe) << "[input]\nfiles = [\"session.txt\"]\nunits = \"mm\"\n\n[photos]\nlateral = \"photo-lateral.png\"\n"
                          << "grid_mm = " << recipeGridMm << "\ncorrect = " << (correct ? "true" : "false")
                          << (cameraHeightMm > 0 && recipeKnowsCamera ? "\ncamera_height_mm = " + std::to_string(cameraHeightMm) : "")
                          << "\n\n[tolerances]\ndigitizer_mm = 0.2\n";
  return w;
}

test_support::Fidelity againstTruth(const WrittenCast& w, const BodyModel& model) {
  Mesh truth = ParametricBody(w.cast.body).mesh(400, 128);
  const Eigen::Isometry3d map = model.curves.digitizerToBody * w.cast.bodyToDigitizer;
  for (auto& v : truth.vertices) v = map * v;
  return test_support::fidelity(truth, model.print.mesh.mesh);
}

// The registration's pitch against the truth, radians (+: the photo turned tail up in the model's
// frame): the turn of the truth's x axis through the photo and the registration, less its turn
// through the digitizer poses. A pitch error p shows as a false bend p·(x − head).
double pitchErrorRad(const WrittenCast& w, const BodyModel& model) {
  if (!model.correction) return 0.0;
  const Eigen::Matrix3d throughPhoto = model.correction->gridToBody * w.bodyToGrid;
  const Eigen::Matrix3d throughPoses = (model.curves.digitizerToBody * w.cast.bodyToDigitizer).linear();
  return std::atan2(throughPhoto(1, 0), throughPhoto(0, 0)) - std::atan2(throughPoses(2, 0), throughPoses(0, 0));
}

struct CastFigures {
  test_support::Fidelity undistorted, uncorrected, corrected;
  double undistortedMoveMm = 0.0;  // the correction's largest move of the undistorted cast's surface
  double scale = 0.0;              // registration scale of the undistorted cast (photo mm per model mm)
  double distortedScale = 0.0;     // ... of the distorted one (its bend and distension pull it)
  double pitchRad = 0.0, distortedPitchRad = 0.0;  // the registrations' pitch errors (printed, not asserted)
};

CastFigures measure(const CastCase& c) {
  CastFigures f;
  SimulateOptions o;
  o.seed = c.seed;
  o.species = c.species;
  const std::string name = c.species + "-" + std::to_string(c.seed);
  // The undistorted cast: as built, and how far its correction moves the surface.
  const WrittenCast plain = writeCast(o, scratch(name + "-plain"), false);
  const BodyModel plainModel = build(recipeFromInputs({plain.recipe}));
  f.undistorted = againstTruth(plain, plainModel);
  const WrittenCast plainCorrected = writeCast(o, scratch(name + "-plain-corrected"), true);
  const BodyModel plainCorrectedModel = build(recipeFromInputs({plainCorrected.recipe}));
  f.undistortedMoveMm = test_support::fidelity(plainModel.print.mesh.mesh, plainCorrectedModel.print.mesh.mesh).hausdorffMm;
  EXPECT_TRUE(plainCorrectedModel.correction);
  f.scale = plainCorrectedModel.correction ? plainCorrectedModel.correction->registrationScale : 0.0;
  f.pitchRad = pitchErrorRad(plainCorrected, plainCorrectedModel);
  // The distorted cast, without and with the correction.
  o.bendMm = c.bendMm;
  o.distension = c.distension;
  const WrittenCast raw = writeCast(o, scratch(name + "-raw"), false);
  f.uncorrected = againstTruth(raw, build(recipeFromInputs({raw.recipe})));
  const WrittenCast fixed = writeCast(o, scratch(name + "-fixed"), true);
  const BodyModel corrected = build(recipeFromInputs({fixed.recipe}));
  f.corrected = againstTruth(fixed, corrected);
  EXPECT_TRUE(corrected.correction && corrected.correction->applied);
  f.distortedScale = corrected.correction ? corrected.correction->registrationScale : 0.0;
  f.distortedPitchRad = pitchErrorRad(fixed, corrected);
  std::printf("%-9s seed %2llu bend %+5.2f mm distension %4.1f %%: H/RMS undistorted %.3f/%.3f, uncorrected %.3f/%.3f, "
              "corrected %.3f/%.3f mm; undistorted moved %.4f mm; scale %.5f (distorted %.5f); pitch error %+.4f rad "
              "(distorted %+.4f)\n",
              c.species.c_str(), static_cast<unsigned long long>(c.seed), c.bendMm, 100.0 * c.distension,
              f.undistorted.hausdorffMm, f.undistorted.rmsMm, f.uncorrected.hausdorffMm, f.uncorrected.rmsMm,
              f.corrected.hausdorffMm, f.corrected.rmsMm, f.undistortedMoveMm, f.scale, f.distortedScale,
              f.pitchRad, f.distortedPitchRad);
  return f;
}

// The Done-when of the correction, per cast.
void expectDoneWhen(const CastCase& c) {
  const CastFigures f = measure(c);
  const std::string what = c.species + " seed " + std::to_string(c.seed);
  EXPECT_LE(f.corrected.rmsMm, 0.2) << what;
  EXPECT_LE(f.corrected.hausdorffMm, f.undistorted.hausdorffMm + 0.25 * (f.uncorrected.hausdorffMm - f.undistorted.hausdorffMm))
      << what;
  EXPECT_LE(f.undistortedMoveMm, 0.05) << what;
  EXPECT_NEAR(f.scale, 1.0, 0.002) << what;           // the photo shows the fish at its true size
  EXPECT_NEAR(f.distortedScale, 1.0, 0.006) << what;
}

// Random casts: tail displaced 3–8 mm either way, belly distended 3–15 % of the body height.
std::vector<CastCase> randomCases(int count, std::uint64_t seed0) {
  std::vector<CastCase> cases;
  SimRandom rng(mixSeed(seed0, 77));
  for (int i = 0; i < count; ++i) {
    const double bend = rng.uniform(3.0, 8.0) * (rng.coin() ? 1.0 : -1.0);
    cases.push_back({i % 2 ? "stout" : "albifrons", seed0 + static_cast<std::uint64_t>(i), bend, rng.uniform(0.03, 0.15)});
  }
  return cases;
}

}  // namespace

TEST(PhotoCorrection, FourCastsOfTwoSpeciesMeetTheDoneWhen) {
  for (const CastCase& c : randomCases(4, 101)) expectDoneWhen(c);
}

TEST(PhotoCorrection, DISABLED_TwelveCastsOfTwoSpecies) {
  for (const CastCase& c : randomCases(12, 201)) expectDoneWhen(c);
}

TEST(PhotoCorrection, AMirroredPhotoIsAnInputErrorNamingIt) {
  SimulateOptions o;
  o.seed = 5;
  const WrittenCast w = writeCast(o, scratch("mirrored"), true, true);
  try {
    build(recipeFromInputs({w.recipe}));
    FAIL() << "a mirrored photo was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    const std::string message = e.what();
    EXPECT_NE(message.find("photo-lateral.png"), std::string::npos) << message;
    EXPECT_NE(message.find("mirrored"), std::string::npos) << message;
  }
}

TEST(PhotoCorrection, AGridSpacingThreePercentOffIsRecoveredAsTheScaleWithAWarning) {
  SimulateOptions o;
  o.seed = 6;
  const WrittenCast w = writeCast(o, scratch("spacing"), true, false, 10.3);  // the photo's lines are 10 mm apart
  const BodyModel m = build(recipeFromInputs({w.recipe}));
  ASSERT_TRUE(m.correction);
  EXPECT_NEAR(m.correction->registrationScale, 1.03, 0.002);
  bool warned = false;
  for (const auto& warning : m.warnings) warned = warned || warning.message.find("long on the photo") != std::string::npos;
  EXPECT_TRUE(warned);
  // The photo is scaled to the specimen: an undistorted cast is not corrected.
  EXPECT_LT(m.correction->correction.maxMoveMm, 0.05);
}

// A photo from a camera 300 mm above the grid shows the fish's outline (its mid-plane, the
// largest half-width above the grid for a fish lying level) magnified about the nadir by
// d/(D − d), about 1.9 % on the sample. Told the camera's height, the build moves the outline
// back to the rails' plane and the photo's scale is the specimen's again; not told, the
// registration takes the magnification for a larger fish (the magnification of a level outline
// is a similarity, so in both cases an undistorted cast is not corrected).
TEST(PhotoCorrection, TheCameraHeightCorrectsTheOutlinesParallax) {
  SimulateOptions o;
  o.seed = 8;
  const WrittenCast told = writeCast(o, scratch("parallax-told"), true, false, 10.0, 300.0, true);
  const BodyModel m = build(recipeFromInputs({told.recipe}));
  ASSERT_TRUE(m.correction);
  ASSERT_TRUE(m.correction->cameraHeightMm);
  EXPECT_DOUBLE_EQ(*m.correction->cameraHeightMm, 300.0);
  const WrittenCast untold = writeCast(o, scratch("parallax-untold"), true, false, 10.0, 300.0, false);
  const BodyModel n = build(recipeFromInputs({untold.recipe}));
  ASSERT_TRUE(n.correction);
  EXPECT_FALSE(n.correction->cameraHeightMm);
  std::printf("registration scale with the camera height %.5f, without %.5f; largest correction %.3f mm, without %.3f mm\n",
              m.correction->registrationScale, n.correction->registrationScale, m.correction->correction.maxMoveMm,
              n.correction->correction.maxMoveMm);
  EXPECT_NEAR(m.correction->registrationScale, 1.0, 0.003);
  EXPECT_GT(n.correction->registrationScale - 1.0, 0.015);
  EXPECT_LT(m.correction->correction.maxMoveMm, 0.05);
  EXPECT_LT(n.correction->correction.maxMoveMm, 0.05);
}

// correction.png: the build makes the figure from the photo and writes it with the outputs; the
// manifest names it. (Its content is checked in tests/photo/test_correction_figure.cpp.)
TEST(PhotoCorrection, TheBeforeAfterFigureIsMadeAndWritten) {
  SimulateOptions o;
  o.seed = 9;
  o.bendMm = 6.0;
  const WrittenCast w = writeCast(o, scratch("figure"), true);
  const BodyModel m = build(recipeFromInputs({w.recipe}));
  ASSERT_TRUE(m.correction);
  const std::string& png = m.correction->figurePng;
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(build(recipeFromInputs({w.recipe})).correction->figurePng, png);  // the same bytes again
}

// The photo's errors come out of bodymodel::build as they come out of its stages, whether the
// photo is read beside the curve stage (two threads) or after it (one): a photo without a grid
// (the calibration's error, while the silhouette is being found beside it) and one without a fish.
TEST(PhotoCorrection, APhotoWithoutAGridOrAFishIsAnInputErrorNamingItWithOneOrTwoThreads) {
  SimulateOptions o;
  o.seed = 12;
  for (const bool grid : {false, true}) {
    const WrittenCast w = writeCast(o, scratch(grid ? "no-fish" : "no-grid"));
    PhotoRenderOptions render;
    render.seed = o.seed;
    fitGridToBody(render, w.cast.body);
    BodyParameters speck = w.cast.body;  // without a fish: a 6 mm speck of dirt on the grid
    speck.lengthMm = 6.0;
    speck.maxHeightMm = 1.5;
    if (!grid) render.gridLevel = render.paperLevel;  // plain paper: the lines are not printed
    writePng(renderLateralPhoto(ParametricBody(grid ? speck : w.cast.body), render), w.recipe.parent_path() / "photo-lateral.png");
    for (const int threads : {1, 2}) {
      BuildOptions options;
      options.threads = threads;
      try {
        build(recipeFromInputs({w.recipe}), options);
        ADD_FAILURE() << "no error for a photo without a " << (grid ? "fish" : "grid");
      } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.kind(), ErrorKind::Input) << what;
        EXPECT_NE(what.find("photo-lateral.png"), std::string::npos) << what;
        EXPECT_NE(what.find(grid ? "no fish found on the photo" : "no grid found on the photo"), std::string::npos) << what;
      }
    }
  }
}
