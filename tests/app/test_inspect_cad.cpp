// `bodymodel inspect` on STEP and IGES files: a box and the swept body solid with their known
// counts, validity and measures, and damaged files as one input error naming the file.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeBox.hxx>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "app/program_run.hpp"
#include "bodymodel/body_solid.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/exporters/cad_writers.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/sweep.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

class InspectCad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bodymodel_inspect_cad_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // `inspect ARGS`: stdout only, or stderr only.
  test::ProgramRun inspect(const std::string& args) { return test::runProgram("inspect " + args, "2>/dev/null"); }
  test::ProgramRun inspectErrors(const std::string& args) { return test::runProgram("inspect " + args, "2>&1 >/dev/null"); }
  std::string quoted(const fs::path& path) const { return "'" + path.string() + "'"; }
  fs::path dir_;
};

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(InspectCad, ABoxInStepAndIgesHasItsKnownCountsAndMeasures) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape();
  writeStep(box, dir_ / "box.step", {"box"});
  writeIges(box, dir_ / "box.IGS", {"box"});
  const test::ProgramRun run = inspect("--json " + quoted(dir_ / "box.step") + " " + quoted(dir_ / "box.IGS"));
  ASSERT_EQ(run.status, 0) << run.out;
  const auto report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report.size(), 2u);
  EXPECT_EQ(report[0]["format"], "STEP");
  EXPECT_EQ(report[1]["format"], "IGES");
  for (const auto& file : report) {
    EXPECT_EQ(file["solids"], 1) << file;
    EXPECT_EQ(file["shells"], 1) << file;
    EXPECT_EQ(file["closed_shells"], 1) << file;
    EXPECT_EQ(file["faces"], 6) << file;
    EXPECT_EQ(file["edges"], 12) << file;
    EXPECT_EQ(file["closed"], true) << file;
    EXPECT_EQ(file["valid"], true) << file;
    EXPECT_EQ(file["boolean_check_valid"], true) << file;
    EXPECT_TRUE(file["boolean_check_findings"].empty()) << file;
    EXPECT_NEAR(file["volume_mm3"].get<double>(), 6000.0, 1e-6) << file;
    EXPECT_NEAR(file["area_mm2"].get<double>(), 2200.0, 1e-6) << file;
    EXPECT_NEAR(file["bbox_max_mm"][2].get<double>() - file["bbox_min_mm"][2].get<double>(), 30.0, 1e-3) << file;
  }
}

TEST_F(InspectCad, TheTextReportNamesEachFinding) {
  writeStep(BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape(), dir_ / "box.stp", {"box"});
  const test::ProgramRun run = inspect(quoted(dir_ / "box.stp"));
  ASSERT_EQ(run.status, 0) << run.out;
  for (const char* line :
       {"  format              STEP (B-rep)\n", "  solids              1\n", "  shells              1 (1 closed)\n",
        "  faces               6\n", "  closed              yes\n", "  valid               yes (BRepCheck_Analyzer)\n",
        "  boolean check       yes (BRepAlgoAPI_Check)\n", "  volume              6000.000 mm³\n",
        "  area                2200.000 mm²\n"})
    EXPECT_NE(run.out.find(line), std::string::npos) << "missing: " << line << "in:\n" << run.out;
}

TEST_F(InspectCad, TheSweptBodySolidReportsTheVolumeAndAreaItWasBuiltWith) {
  const BodySolid solid = makeBodySolid(sweepSurface(buildCurveSet(simulateCast({}).session)).surface);
  writeIges(solid.solid, dir_ / "surface.igs", {"fish"});
  const test::ProgramRun run = inspect("--json " + quoted(dir_ / "surface.igs"));
  ASSERT_EQ(run.status, 0) << run.out;
  const auto file = nlohmann::json::parse(run.out)[0];
  EXPECT_EQ(file["solids"], 1);
  EXPECT_EQ(file["faces"], 1);
  EXPECT_EQ(file["closed"], true);
  EXPECT_EQ(file["valid"], true);
  EXPECT_NEAR(file["volume_mm3"].get<double>(), solid.volumeMm3, 1e-5 * solid.volumeMm3);
  EXPECT_NEAR(file["area_mm2"].get<double>(), solid.areaMm2, 1e-5 * solid.areaMm2);
}

// Every damaged file gives exit status 2 and one "error: FILE: ..." line, never a signal.
void expectOneInputError(const test::ProgramRun& run, const fs::path& file) {
  EXPECT_EQ(run.status, 2) << file << " (-1: ended by a signal)\n" << run.out;
  EXPECT_EQ(run.out.rfind("error: " + file.string() + ":", 0), 0u) << run.out;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
}

TEST_F(InspectCad, TruncatedGarbledAndEmptyFilesAreInputErrorsNamingTheFile) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape();
  writeStep(box, dir_ / "box.step", {"box"});
  writeIges(box, dir_ / "box.igs", {"box"});
  const std::string step = readBytes(dir_ / "box.step"), iges = readBytes(dir_ / "box.igs");
  std::ofstream(dir_ / "cut.step", std::ios::binary) << step.substr(0, step.size() / 2);
  std::ofstream(dir_ / "cut.igs", std::ios::binary) << iges.substr(0, iges.size() / 2);
  std::ofstream(dir_ / "empty.step", std::ios::binary);
  std::ofstream(dir_ / "text.igs", std::ios::binary) << "a note, not an IGES file\n";
  std::mt19937 random(8);
  for (int copy = 0; copy < 4; ++copy) {
    std::string garbled = copy % 2 ? iges : step;
    for (int k = 0; k < 40; ++k) garbled[random() % garbled.size()] = static_cast<char>(random() % 256);
    std::ofstream(dir_ / ("garbled" + std::to_string(copy) + (copy % 2 ? ".igs" : ".step")), std::ios::binary) << garbled;
  }
  int readable = 0;
  for (const char* name : {"cut.step", "cut.igs", "empty.step", "text.igs", "garbled0.step", "garbled1.igs",
                           "garbled2.step", "garbled3.igs"}) {
    SCOPED_TRACE(name);
    const test::ProgramRun run = inspectErrors(quoted(dir_ / name));
    if (run.status == 0) {  // a byte changed in a name or a comment can leave a readable file
      ++readable;
      continue;
    }
    expectOneInputError(run, dir_ / name);
  }
  EXPECT_LE(readable, 1) << "40 changed bytes should break most copies";
  EXPECT_EQ(inspectErrors(quoted(dir_ / "cut.step")).out,
            "error: " + (dir_ / "cut.step").string() +
                ": not a readable STEP file; expected a valid STEP file with a solid or surfaces\n");
  EXPECT_EQ(inspectErrors(quoted(dir_ / "empty.step")).out,
            "error: " + (dir_ / "empty.step").string() +
                ": the file is empty; expected a STEP file with a solid or surfaces\n");
}

TEST_F(InspectCad, TheStepFileThatCrashedOpenCascadeIsAnInputError) {
  const fs::path reported = fs::path(BODYMODEL_SHARED_DIR) / "regressions/step-reader-segv.step";
  if (!fs::exists(reported)) GTEST_SKIP() << reported << " is not in this checkout";
  const test::ProgramRun run = inspectErrors(quoted(reported));
  expectOneInputError(run, reported);
  EXPECT_EQ(run.out, "error: " + reported.string() +
                         ": the file is damaged: OpenCASCADE's STEP reader crashed on it (segmentation fault); "
                         "expected a valid STEP file with a solid or surfaces\n");
}

}  // namespace
}  // namespace bodymodel
