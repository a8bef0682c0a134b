// `bodymodel build` and `bodymodel check` on the shipped sample, run as a user would.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bodymodel/importers/mesh_reader.hpp"

namespace fs = std::filesystem;

namespace {
struct ProgramRun {
  int status = -1;
  std::string out;
};

ProgramRun run(const std::string& arguments) {
  ProgramRun r;
  const std::string command = std::string(BODYMODEL_BINARY_PATH) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) r.out += buffer;
  const int raw = pipe ? pclose(pipe) : -1;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kRecipe = std::string(BODYMODEL_SOURCE_DIR) + "/samples/albifrons/recipe.toml";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("bodymodel_app_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

const nlohmann::json* output(const nlohmann::json& manifest, const std::string& path) {
  for (const auto& o : manifest["outputs"])
    if (o["path"] == path) return &o;
  return nullptr;
}
}  // namespace

TEST(CheckCommand, ReportsTwoRailsAndFifteenSectionsOfTheSample) {
  const ProgramRun r = run("check " + kRecipe);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 rails, 15 sections"), std::string::npos) << r.out;
  // worst fairing RMS within 0.1 mm of the simulated 0.2 mm noise
  const auto at = r.out.find("worst fairing RMS ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LE(std::stod(r.out.substr(at + 18)), 0.3);
  EXPECT_NE(r.out.find("digitized points to surface RMS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("session.txt:"), std::string::npos) << "worst points name file:line\n" << r.out;
}

TEST(BuildCommand, SampleGivesTheContractedMeshesAndFigures) {
  const fs::path out = scratch("build");
  const ProgramRun r = run("build " + kRecipe + " -o " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json m;
  std::ifstream(out / "manifest.json") >> m;
  const auto* low = output(m, "low-15x6.obj");
  const auto* high = output(m, "high-70x22.obj");
  ASSERT_TRUE(low && high);
  EXPECT_EQ((*low)["faces"], 90);
  EXPECT_EQ((*low)["vertices"], 86);
  EXPECT_EQ((*low)["grid"], nlohmann::json({15, 6}));
  EXPECT_EQ((*high)["faces"], 1540);
  EXPECT_EQ((*high)["vertices"], 1520);
  const auto& print = m["quality"]["print"];
  EXPECT_EQ(print["watertight"], true);
  EXPECT_EQ(print["parts"], 1);
  EXPECT_EQ(print["degenerate_faces"], 0);
  EXPECT_EQ(print["self_intersecting"], false);
  EXPECT_LE(print["max_chord_mm"].get<double>(), 0.0042);
  EXPECT_LE(m["quality"]["rms_mm"].get<double>(), 0.25);
  // Two independent volumes agree: the B-rep solid's (OpenCASCADE) and the print mesh's (CGAL),
  // which lies within max_chord of the surface, so within max_chord x area of it.
  const double solidVolume = m["quality"]["solid"]["volume_mm3"].get<double>();
  const double meshVolume = print["volume_mm3"].get<double>();
  EXPECT_NEAR(meshVolume, solidVolume, print["max_chord_mm"].get<double>() * print["area_mm2"].get<double>());
  EXPECT_TRUE(fs::exists(out / "surface.step"));
  EXPECT_TRUE(fs::exists(out / "surface.igs"));
  EXPECT_TRUE(m["timings_ms"].contains("sweep"));
  // The files re-import (assimp) with the manifest's counts.
  for (const std::string f : {"low-15x6.obj", "low-15x6.ply", "low-15x6.off", "high-70x22.obj", "high-70x22.ply"}) {
    const bodymodel::Mesh mesh = bodymodel::readMesh(out / f);
    const auto* o = output(m, f);
    ASSERT_TRUE(o) << f;
    EXPECT_EQ(mesh.faces.size(), (*o)["faces"].get<std::size_t>()) << f;
    EXPECT_EQ(mesh.vertices.size(), (*o)["vertices"].get<std::size_t>()) << f;
  }
  for (const std::string f : {"low-15x6.3mf", "low-15x6.gltf", "high-70x22.3mf", "high-70x22.gltf", "print.stl", "print.3mf"}) {
    const bodymodel::Mesh mesh = bodymodel::readMesh(out / f);
    const auto* o = output(m, f);
    ASSERT_TRUE(o) << f;
    EXPECT_EQ(mesh.triangleCount(), (*o)["validation"]["triangles"].get<std::size_t>()) << f;
  }
  // admesh, an independent reader, agrees: one part, nothing disconnected or degenerate.
  if (std::system("command -v admesh > /dev/null 2>&1") == 0) {
    std::string report;
    FILE* pipe = popen(("admesh " + (out / "print.stl").string() + " 2>&1").c_str(), "r");
    char buffer[4096];
    while (pipe && fgets(buffer, sizeof buffer, pipe)) report += buffer;
    if (pipe) pclose(pipe);
    auto figure = [&](const std::string& label) {
      const auto at = report.find(label);
      if (at == std::string::npos) return -1L;
      return std::strtol(report.c_str() + report.find(':', at) + 1, nullptr, 10);
    };
    EXPECT_EQ(figure("Number of parts"), 1) << report;
    EXPECT_EQ(figure("Degenerate facets"), 0) << report;
    EXPECT_EQ(figure("Total disconnected facets"), 0) << report;
  }
  fs::remove_all(out);
}

TEST(BuildCommand, SameInputsGiveByteIdenticalGeometryFiles) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  ASSERT_EQ(run("build " + kRecipe + " -o " + a.string() + " --quiet").status, 0);
  ASSERT_EQ(run("build " + kRecipe + " -o " + b.string() + " --quiet").status, 0);
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json") continue;  // carries timings
    EXPECT_EQ(bytes(entry.path()), bytes(b / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 17u);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(BuildCommand, AFailureLeavesAnExistingOutputFolderUntouched) {
  const fs::path out = scratch("atomic");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "earlier results";
  const fs::path bad = scratch("bad_input");
  fs::create_directories(bad);
  std::ofstream(bad / "session.txt") << "dorsal rail\n1 2 3\n4 5 6\n7 8 9\n10 11 12\n\nsection 1\n1 2\n";
  const ProgramRun r = run("build " + (bad / "session.txt").string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("session.txt:8:"), std::string::npos) << r.out;
  EXPECT_EQ(bytes(out / "keep.txt"), "earlier results");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1u);
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".partial"), std::string::npos)
        << "staging folder left behind: " << e.path();
  fs::remove_all(out);
  fs::remove_all(bad);
}

// A STEP file that crashes OpenCASCADE's loader (fuzzing found it; a segfault before) and the
// input it was first reported with, when the checkout has it.
TEST(CheckCommand, AStepFileThatCrashesTheCadReaderIsOneInputError) {
  std::vector<fs::path> files{fs::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/step/crash_empty_parameter_in_nested_lists.step"};
  if (const fs::path reported = fs::path(BODYMODEL_SHARED_DIR) / "regressions/step-reader-segv.step"; fs::exists(reported))
    files.push_back(reported);
  for (const fs::path& file : files) {
    const ProgramRun r = run("check '" + file.string() + "'");
    EXPECT_EQ(r.status, 2) << file << " (-1: ended by a signal)\n" << r.out;
    EXPECT_EQ(r.out, "error: " + file.string() +
                         ": the file is damaged: OpenCASCADE's STEP reader crashed on it (segmentation fault); "
                         "expected a valid STEP file with curves\n");
  }
}

TEST(BuildCommand, UsageErrorsExitWithStatus2) {
  EXPECT_EQ(run("build").status, 2);
  EXPECT_EQ(run("build " + kRecipe + " --low 1x6 -o /tmp/never").status, 2);
  const ProgramRun r = run("build " + kRecipe + " --units furlongs -o /tmp/never");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown unit 'furlongs'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists("/tmp/never"));
}
