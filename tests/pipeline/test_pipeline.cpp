// bodymodel::build on the shipped sample, called as a tracker or a notebook would: every
// stage's result and figures, without writing a file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include <mutex>
#include <set>

#include "bodymodel/pipeline.hpp"

using namespace bodymodel;

namespace {

const std::filesystem::path kRecipe = std::filesystem::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml";

// One build of the sample for the whole suite (about a second).
const BodyModel& sample() {
  static const BodyModel model = build(recipeFromInputs({kRecipe}));
  return model;
}

class RecordingProgress : public ProgressSink {
 public:
  void stageStarted(std::string_view stage) override {
    const std::lock_guard lock(mutex_);
    started.insert(std::string(stage));
  }
  void stageFinished(std::string_view stage, double ms) override {
    const std::lock_guard lock(mutex_);
    EXPECT_TRUE(started.count(std::string(stage))) << stage << " finished before it started";
    EXPECT_GE(ms, 0.0);
    finished.insert(std::string(stage));
  }
  std::set<std::string> started, finished;

 private:
  std::mutex mutex_;
};

}  // namespace

TEST(Pipeline, SampleGivesTheContractedMeshesAndFigures) {
  const BodyModel& m = sample();
  EXPECT_EQ(m.curves.sections.size(), 15u);
  EXPECT_EQ(m.low.mesh.faces.size(), 90u);
  EXPECT_EQ(m.low.mesh.vertices.size(), 86u);
  EXPECT_EQ(m.high.mesh.faces.size(), 1540u);
  EXPECT_EQ(m.high.mesh.vertices.size(), 1520u);
  EXPECT_TRUE(m.low.validation.closed);
  EXPECT_TRUE(m.high.validation.orientedOutward);
  const MeshValidation& print = m.print.validation;
  EXPECT_TRUE(print.closed);
  EXPECT_EQ(print.parts, 1u);
  EXPECT_EQ(print.degenerateFaces, 0u);
  EXPECT_TRUE(print.selfIntersectionsChecked);
  EXPECT_FALSE(print.selfIntersecting);
  EXPECT_TRUE(print.orientedOutward);
  EXPECT_LE(m.print.mesh.max_chord_mm, 0.0042);
  EXPECT_LE(m.surface.raw.rmsMm, 0.25);
  // Two independent volumes agree: the B-rep solid's (OpenCASCADE) and the print mesh's (CGAL),
  // which lies within max_chord of the surface, so within max_chord x area of it.
  ASSERT_TRUE(print.volume);
  EXPECT_NEAR(*print.volume, m.solid.volumeMm3, m.print.mesh.max_chord_mm * print.area);
  EXPECT_FALSE(m.solid.solid.IsNull());
}

TEST(Pipeline, EveryStageIsTimedAndTheRecipeKept) {
  const BodyModel& m = sample();
  for (const char* stage : {"read", "curves", "sweep", "point deviation", "solid", "low mesh", "high mesh", "print mesh", "validate print"})
    EXPECT_GT(m.timing(stage), 0.0) << stage;
  EXPECT_EQ(m.timings.front().stage, "read");
  EXPECT_EQ(m.recipe.low.stations, 15);
  EXPECT_EQ(m.recipe.input.files.size(), 1u);
  EXPECT_FALSE(m.session.curves.empty());
  // The sample names a lateral photo: the correction ran; the sample is an undistorted cast,
  // so it measures differences within the comparison's tolerance and applies none.
  EXPECT_GT(m.timing("correction"), 0.0);
  ASSERT_TRUE(m.correction);
  EXPECT_EQ(m.correction->table.size(), m.curves.sections.size());
  EXPECT_FALSE(m.correction->correction.any());
  EXPECT_NEAR(m.correction->registrationScale, 1.0, 0.002);
  EXPECT_LT(m.correction->registrationRmsMm, 0.1);
  EXPECT_GT(m.correction->mirroredRmsMm, 5 * m.correction->registrationRmsMm);
  for (const auto& w : m.warnings) EXPECT_EQ(w.message.find("photo"), std::string::npos) << w.str();
}

TEST(Pipeline, StopsAfterTheSweepWithTheFitAndNoMeshes) {
  RecordingProgress progress;
  BuildOptions options;
  options.stopAfter = BuildStage::Sweep;
  const BodyModel m = build(recipeFromInputs({kRecipe}), options, &progress);
  EXPECT_TRUE(m.surface.surface);
  EXPECT_EQ(m.surface.raw.points, sample().surface.raw.points);
  EXPECT_DOUBLE_EQ(m.surface.raw.rmsMm, sample().surface.raw.rmsMm);
  EXPECT_TRUE(m.low.mesh.faces.empty());
  EXPECT_TRUE(m.solid.solid.IsNull());
  EXPECT_EQ(progress.started, (std::set<std::string>{"read", "curves", "correction", "sweep"}));
  EXPECT_EQ(progress.finished, progress.started);
}

TEST(Pipeline, OneThreadGivesTheSameModelAsMany) {
  RecordingProgress progress;
  BuildOptions one;
  one.threads = 1;
  const BodyModel m = build(recipeFromInputs({kRecipe}), one, &progress);
  EXPECT_EQ(m.print.mesh.mesh.vertices, sample().print.mesh.mesh.vertices);
  EXPECT_EQ(m.print.mesh.mesh.faces, sample().print.mesh.mesh.faces);
  EXPECT_EQ(m.high.mesh.vertices, sample().high.mesh.vertices);
  EXPECT_DOUBLE_EQ(m.solid.volumeMm3, sample().solid.volumeMm3);
  EXPECT_EQ(progress.finished.size(), 12u);  // read, curves, correction, sweep, point deviation, solid, 3 meshes, 3 validations
  EXPECT_DOUBLE_EQ(m.surface.raw.rmsMm, sample().surface.raw.rmsMm);
}

TEST(Pipeline, DigitizerFilesAndOptionsInCodeBuildLikeTheRecipe) {
  Recipe r;
  r.input.files = {std::filesystem::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/session.txt"};
  r.low = {10, 4};
  BuildOptions options;
  options.stopAfter = BuildStage::All;
  const BodyModel m = build(r, options);
  EXPECT_EQ(m.low.mesh.faces.size(), 40u);
  EXPECT_EQ(m.low.mesh.vertices.size(), 9u * 4u + 2u);
  EXPECT_DOUBLE_EQ(m.surface.raw.rmsMm, sample().surface.raw.rmsMm);
}

TEST(Pipeline, BadInputIsOneErrorNamingFileAndLine) {
  Recipe r;
  r.input.files = {std::filesystem::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/no-such-session.txt"};
  EXPECT_THROW(build(r), Error);
  r.input.files.clear();
  try {
    build(r);
    FAIL() << "a recipe without files built";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("names no digitizer file"), std::string::npos) << e.what();
  }
  r.input.files = {kRecipe.parent_path() / "session.txt"};
  r.print.targetTriangles = 10;
  EXPECT_THROW(build(r), Error);
}

// A triangle budget anywhere from the smallest allowed up to a fine mesh is met within 1 %
// by a printable mesh, on a surface with many knots (the sample's 48x64 control points seed
// about 6000 triangles when every knot is a seed).
TEST(Pipeline, PrintTriangleBudgetsFromTheSmallestAllowedAreMet) {
  const Recipe base = recipeFromInputs({kRecipe});
  for (std::size_t target : {PrintMeshOptions::kMinTargetTriangles, std::size_t{1000}, std::size_t{4000}, std::size_t{20000}}) {
    SCOPED_TRACE(target);
    Recipe r = base;
    r.print.targetTriangles = target;
    const BodyModel m = build(r);
    EXPECT_NEAR(static_cast<double>(m.print.mesh.triangles), static_cast<double>(target), 0.01 * static_cast<double>(target));
    EXPECT_FALSE(printMeshProblem(m).has_value()) << *printMeshProblem(m);
  }
}

// A tolerance that cannot be met is a warning with its figures and a complete model; with
// strict it is an error naming the recipe key.
TEST(Pipeline, AMissedToleranceWarnsWithFiguresOrWithStrictFails) {
  Recipe r = recipeFromInputs({kRecipe});
  r.sweep.toleranceMm = 0.01;  // the faired curves lie about 0.03 mm from any surface through the swept grid
  const BodyModel m = build(r);
  EXPECT_FALSE(m.surface.withinTolerance());
  EXPECT_EQ(m.low.mesh.faces.size(), 90u);
  bool warned = false;
  for (const auto& w : m.warnings) warned |= w.message.find("over the tolerance of 0.010 mm (tolerances.surface_mm)") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_TRUE(sample().surface.withinTolerance());
  BuildOptions strict;
  strict.strict = true;
  strict.stopAfter = BuildStage::Sweep;
  try {
    build(r, strict);
    FAIL() << "strict accepted a missed tolerance";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Geometry);
    EXPECT_NE(std::string(e.what()).find("tolerances.surface_mm"), std::string::npos) << e.what();
  }
}

// A session or photo file the recipe names but the disk lacks: the recipe line and the path
// that was looked for.
TEST(Pipeline, AMissingFileNamedByTheRecipeNamesTheRecipeLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("bodymodel_pipeline_missing_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "recipe.toml") << "[input]\nfiles = [\"sesion.txt\"]\n\n[photos]\nlateral = \"side.png\"\n";
  std::filesystem::copy_file(kRecipe.parent_path() / "session.txt", dir / "session.txt");
  const auto errorOf = [&] {
    try {
      build(recipeFromInputs({dir / "recipe.toml"}));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string e = errorOf();
  EXPECT_NE(e.find((dir / "recipe.toml").string() + ":2:9: 'input.files' names sesion.txt, which does not exist (looked for " +
                   (dir / "sesion.txt").string() + ")"),
            std::string::npos) << e;
  std::ofstream(dir / "recipe.toml") << "[input]\nfiles = [\"session.txt\"]\n\n[photos]\nlateral = \"side.png\"\n";
  e = errorOf();
  EXPECT_NE(e.find("recipe.toml:5:11: 'photos.lateral' names side.png, which does not exist"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}
