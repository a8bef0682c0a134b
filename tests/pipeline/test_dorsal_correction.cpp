// The correction against the top (dorsal) photo, end to end through bodymodel::build: simulated
// casts of two species, bent sideways and changed in width, each with its lateral and its top
// photo of the undistorted fish; the corrected print surface against the truth, beside the
// uncorrected and the undistorted cast's.
//
// The default suite runs 4 casts; the CTest label `correction` runs 10 more (the test
// DorsalCorrection.DISABLED_TenCastsOfTwoSpecies).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "bodymodel/exporters/outputs.hpp"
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
  double lateralBendMm;  // tail displacement to the fish's right
  double widthChange;    // the trunk's width, a fraction at most
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-dorsal-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct WrittenCast {
  SimulatedCast cast;
  fs::path recipe;
};

// A simulated cast, its lateral and top photos (of the undistorted fish) and a recipe in `dir`.
// `flipTopPhoto`: the top photo turned upside down (the fish seen from below).
WrittenCast writeCast(const SimulateOptions& o, const fs::path& dir, bool correct = true, bool withTopPhoto = true,
                      bool flipTopPhoto = false) {
  WrittenCast w{simulateCast(o), dir / "recipe.toml"};
  writeMicroScribeText(w.cast.session, dir / "session.txt", {3, true, false});
  PhotoRenderOptions photoOptions;
  photoOptions.seed = o.seed;
  fitGridToBody(photoOptions, w.cast.body);
  const ParametricBody body(w.cast.body);
  writePng(renderLateralPhoto(body, photoOptions), dir / "photo-lateral.png");
  if (withTopPhoto) {
    LateralPhoto top = renderDorsalPhoto(body, photoOptions);
    if (flipTopPhoto)
      for (int r = 0; r < top.height / 2; ++r)
        std::swap_ranges(top.samples.begin() + static_cast<std::ptrdiff_t>(r) * top.width * top.channels,
                         top.samples.begin() + static_cast<std::ptrdiff_t>(r + 1) * top.width * top.channels,
                         top.samples.begin() + static_cast<std::ptrdiff_t>(top.height - 1 - r) * top.width * top.channels);
    writePng(top, dir / "photo-dorsal.png");
  }
  std::ofstream(w.recipe) << "[input]\nfiles = [\"session.txt\"]\nunits = \"mm\"\n\n[photos]\nlateral = \"photo-lateral.png\"\n"
                          << (withTopPhoto ? "dorsal = \"photo-dorsal.png\"\n" : "")
                          << "grid_mm = 10\ncorrect = " << (correct ? "true" : "false") << "\n\n[tolerances]\ndigitizer_mm = 0.2\n";
  return w;
}

test_support::Fidelity againstTruth(const WrittenCast& w, const BodyModel& model) {
  Mesh truth = ParametricBody(w.cast.body).mesh(400, 128);
  const Eigen::Isometry3d map = model.curves.digitizerToBody * w.cast.bodyToDigitizer;
  for (auto& v : truth.vertices) v = map * v;
  return test_support::fidelity(truth, model.print.mesh.mesh);
}

struct CastFigures {
  test_support::Fidelity undistorted, uncorrected, corrected;
  double undistortedMoveMm = 0.0;  // the top photo's correction's largest move of the undistorted cast's surface
  double scale = 0.0;              // the top photo's registration scale on the undistorted cast
  double distortedScale = 0.0;     // ... on the distorted one
};

CastFigures measure(const CastCase& c) {
  CastFigures f;
  SimulateOptions o;
  o.seed = c.seed;
  o.species = c.species;
  const std::string name = c.species + "-" + std::to_string(c.seed);
  // The undistorted cast: corrected against the lateral photo only, and against both.
  const WrittenCast plain = writeCast(o, scratch(name + "-plain"), true, false);
  const BodyModel plainModel = build(recipeFromInputs({plain.recipe}));
  f.undistorted = againstTruth(plain, plainModel);
  const WrittenCast plainTop = writeCast(o, scratch(name + "-plain-top"), true, true);
  const BodyModel plainTopModel = build(recipeFromInputs({plainTop.recipe}));
  f.undistortedMoveMm = test_support::fidelity(plainModel.print.mesh.mesh, plainTopModel.print.mesh.mesh).hausdorffMm;
  EXPECT_TRUE(plainTopModel.dorsalCorrection);
  f.scale = plainTopModel.dorsalCorrection ? plainTopModel.dorsalCorrection->registrationScale : 0.0;
  // The distorted cast, without and with the correction.
  o.lateralBendMm = c.lateralBendMm;
  o.widthChange = c.widthChange;
  const WrittenCast raw = writeCast(o, scratch(name + "-raw"), false);
  f.uncorrected = againstTruth(raw, build(recipeFromInputs({raw.recipe})));
  const WrittenCast fixed = writeCast(o, scratch(name + "-fixed"), true);
  const BodyModel corrected = build(recipeFromInputs({fixed.recipe}));
  f.corrected = againstTruth(fixed, corrected);
  EXPECT_TRUE(corrected.dorsalCorrection && corrected.dorsalCorrection->applied && corrected.dorsalCorrection->correction.any());
  f.distortedScale = corrected.dorsalCorrection ? corrected.dorsalCorrection->registrationScale : 0.0;
  std::printf("%-9s seed %2llu lateral bend %+5.2f mm width %+5.1f %%: H/RMS undistorted %.3f/%.3f, uncorrected %.3f/%.3f, "
              "corrected %.3f/%.3f mm; undistorted moved %.4f mm; scale %.5f (distorted %.5f)\n",
              c.species.c_str(), static_cast<unsigned long long>(c.seed), c.lateralBendMm, 100.0 * c.widthChange,
              f.undistorted.hausdorffMm, f.undistorted.rmsMm, f.uncorrected.hausdorffMm, f.uncorrected.rmsMm,
              f.corrected.hausdorffMm, f.corrected.rmsMm, f.undistortedMoveMm, f.scale, f.distortedScale);
  std::fflush(stdout);
  return f;
}

// The Done-when, per cast.
void expectDoneWhen(const CastCase& c) {
  const CastFigures f = measure(c);
  const std::string what = c.species + " seed " + std::to_string(c.seed);
  EXPECT_LE(f.corrected.rmsMm, 0.2) << what;
  EXPECT_LE(f.corrected.hausdorffMm, f.undistorted.hausdorffMm + 0.25 * (f.uncorrected.hausdorffMm - f.undistorted.hausdorffMm))
      << what;
  EXPECT_LE(f.undistortedMoveMm, 0.05) << what;
  EXPECT_NEAR(f.scale, 1.0, 0.003) << what;  // the photo shows the fish at its true size
  EXPECT_NEAR(f.distortedScale, 1.0, 0.006) << what;
}

// Random casts: tail displaced 3–8 mm either way, the trunk's width changed by 8–20 % either way.
std::vector<CastCase> randomCases(int count, std::uint64_t seed0) {
  std::vector<CastCase> cases;
  SimRandom rng(mixSeed(seed0, 79));
  for (int i = 0; i < count; ++i) {
    const double bend = rng.uniform(3.0, 8.0) * (rng.coin() ? 1.0 : -1.0);
    const double width = rng.uniform(0.08, 0.2) * (rng.coin() ? 1.0 : -1.0);
    cases.push_back({i % 2 ? "stout" : "albifrons", seed0 + static_cast<std::uint64_t>(i), bend, width});
  }
  return cases;
}

}  // namespace

TEST(DorsalCorrection, FourCastsOfTwoSpeciesMeetTheDoneWhen) {
  for (const CastCase& c : randomCases(4, 301)) expectDoneWhen(c);
}

TEST(DorsalCorrection, DISABLED_TenCastsOfTwoSpecies) {
  for (const CastCase& c : randomCases(10, 401)) expectDoneWhen(c);
}

// Seen from below, the fish's outline is its mirror image: a fish is symmetric left to right, so
// that outline fits the model as well, and the build does not call it an error (nor can it
// matter: the mirror image of a symmetric outline is itself). An undistorted cast is then not
// corrected either way round.
TEST(DorsalCorrection, ATopPhotoTurnedOverFitsAsWellAndCorrectsNothing) {
  SimulateOptions o;
  o.seed = 12;
  const WrittenCast w = writeCast(o, scratch("flipped"), true, true, true);
  const BodyModel m = build(recipeFromInputs({w.recipe}));
  ASSERT_TRUE(m.dorsalCorrection);
  EXPECT_NEAR(m.dorsalCorrection->mirroredRmsMm, m.dorsalCorrection->registrationRmsMm, 0.05);
  EXPECT_LT(m.dorsalCorrection->correction.maxMoveMm, 0.05);
}

// The outputs: corrections-dorsal.csv (one row per section), correction-dorsal.png, the
// manifest's correction_dorsal section; the same bytes again.
TEST(DorsalCorrection, TheTableAndTheFigureAreWritten) {
  SimulateOptions o;
  o.seed = 13;
  o.lateralBendMm = -6.0;
  o.widthChange = 0.15;
  const WrittenCast w = writeCast(o, scratch("outputs"), true);
  const BodyModel m = build(recipeFromInputs({w.recipe}));
  ASSERT_TRUE(m.dorsalCorrection);
  const DorsalPhotoCorrection& c = *m.dorsalCorrection;
  ASSERT_EQ(c.table.size(), m.curves.sections.size());
  // The tail moved toward +y (the cast's tail is at −6 mm), the trunk narrowed back (the cast is 15 % wider).
  EXPECT_GT(c.correction.at(0.97 * m.curves.bodyLengthMm).midlineOffsetMm, 4.0);
  double narrowest = 1.0;
  for (const WidthStation& s : c.table) narrowest = std::min(narrowest, s.widthScale);
  EXPECT_LT(narrowest, 0.93);
  EXPECT_GT(c.correction.maxTiltDeg, 0.5);
  const std::string csv = dorsalCorrectionsCsv(m);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "section,x_mm,right_measured_mm,left_measured_mm,right_mm,left_mm,midline_offset_mm,width_scale,tilt_deg,tolerance_mm,applied");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + m.curves.sections.size());
  ASSERT_GT(c.figurePng.size(), 1000u);
  EXPECT_EQ(c.figurePng.substr(1, 3), "PNG");
  const fs::path out = scratch("outputs-written") / "out";
  writeOutputs(m, out);
  EXPECT_TRUE(fs::exists(out / "corrections-dorsal.csv"));
  EXPECT_TRUE(fs::exists(out / "correction-dorsal.png"));
  std::ifstream manifest(out / "manifest.json");
  const std::string text((std::istreambuf_iterator<char>(manifest)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"correction_dorsal\""), std::string::npos);
  EXPECT_EQ(build(recipeFromInputs({w.recipe})).dorsalCorrection->figurePng, c.figurePng);  // the same bytes again
}

// A side photo given as the top one does not match the model's top view: a warning, nothing applied.
TEST(DorsalCorrection, ASidePhotoGivenAsTheTopOneIsAWarningAndNotApplied) {
  SimulateOptions o;
  o.seed = 14;
  const fs::path dir = scratch("side-as-top");
  WrittenCast w = writeCast(o, dir, true, false);
  std::ofstream(w.recipe, std::ios::app) << "\n";
  {
    std::ifstream in(w.recipe);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("grid_mm"), 0, "dorsal = \"photo-lateral.png\"\n");
    std::ofstream(w.recipe) << text;
  }
  const BodyModel m = build(recipeFromInputs({w.recipe}));
  ASSERT_TRUE(m.dorsalCorrection);
  std::printf("a side photo as the top one: registration RMS %.3f mm (mirrored %.3f mm), scale %.4f\n",
              m.dorsalCorrection->registrationRmsMm, m.dorsalCorrection->mirroredRmsMm, m.dorsalCorrection->registrationScale);
  EXPECT_FALSE(m.dorsalCorrection->correction.any());
  bool warned = false;
  for (const auto& warning : m.warnings) warned = warned || warning.message.find("does not match the model's top view") != std::string::npos;
  EXPECT_TRUE(warned);
}
