// `bodymodel inspect`: runs the program on files written by the mesh writers and checks
// what it reports, in text and JSON, and its exit status.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodymodel/exporters/mesh_writers.hpp"
#include "modeler/mesh_shapes.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

struct ProgramRun {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `bodymodel ARGS`, capturing stdout and stderr.
ProgramRun runBodymodel(const std::string& args, const fs::path& errFile) {
  const std::string command = std::string("'") + BODYMODEL_BINARY_PATH + "' " + args + " 2>'" + errFile.string() + "'";
  ProgramRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) run.out.append(buffer.data(), n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(errFile);
  run.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return run;
}

class Inspect : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bodymodel_inspect_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string quoted(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  ProgramRun inspect(const std::string& args) { return runBodymodel("inspect " + args, dir_ / "stderr.txt"); }
  fs::path dir_;
};

TEST_F(Inspect, JsonReportsKnownAnswersForEveryFormat) {
  const Mesh cube = test::cubeMesh(10.0, {1, 2, 3});
  Mesh open = test::cubeMesh(10.0);
  open.faces.pop_back();
  writeMesh(cube, dir_ / "cube.stl");
  writeMesh(cube, dir_ / "cube.obj");
  writeMesh(test::flipped(test::octahedronMesh(6.0)), dir_ / "inside_out.ply");
  writeMesh(open, dir_ / "open.off");
  writeMesh(test::combined(cube, test::cubeMesh(5.0, {30, 0, 0})), dir_ / "two.3mf");
  writeMesh(test::combined(test::cubeMesh(10.0), test::cubeMesh(10.0, {5, 5, 5})), dir_ / "overlap.glb");

  const ProgramRun run = inspect("--json " + quoted("cube.stl") + " " + quoted("cube.obj") + " " + quoted("inside_out.ply") + " " +
                          quoted("open.off") + " " + quoted("two.3mf") + " " + quoted("overlap.glb"));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  ASSERT_EQ(report.size(), 6u);

  const auto& stl = report[0];
  EXPECT_EQ(stl["path"], (dir_ / "cube.stl").string());
  EXPECT_EQ(stl["vertices"], 8);  // STL corners merged
  EXPECT_EQ(stl["faces"], 12);
  EXPECT_EQ(stl["triangle_faces"], 12);
  EXPECT_EQ(stl["parts"], 1);
  EXPECT_EQ(stl["closed"], true);
  EXPECT_EQ(stl["manifold"], true);
  EXPECT_EQ(stl["orientation"], "outward");
  EXPECT_EQ(stl["degenerate_faces"], 0);
  EXPECT_EQ(stl["self_intersecting"], false);
  EXPECT_NEAR(stl["volume_mm3"].get<double>(), 1000.0, 1e-3);
  EXPECT_NEAR(stl["area_mm2"].get<double>(), 600.0, 1e-3);
  EXPECT_NEAR(stl["bbox_min_mm"][2].get<double>(), 3.0, 1e-6);
  EXPECT_NEAR(stl["bbox_max_mm"][0].get<double>(), 11.0, 1e-6);

  const auto& obj = report[1];
  EXPECT_EQ(obj["faces"], 6);  // quads kept
  EXPECT_EQ(obj["quad_faces"], 6);
  EXPECT_NEAR(obj["volume_mm3"].get<double>(), 1000.0, 1e-3);

  const auto& ply = report[2];
  EXPECT_EQ(ply["orientation"], "inward");
  EXPECT_EQ(ply["closed"], true);
  EXPECT_NEAR(ply["volume_mm3"].get<double>(), 4.0 / 3.0 * 216.0, 1e-3);

  const auto& off = report[3];
  EXPECT_EQ(off["closed"], false);
  EXPECT_EQ(off["boundary_edges"], 4);
  EXPECT_TRUE(off["volume_mm3"].is_null());
  EXPECT_NEAR(off["area_mm2"].get<double>(), 500.0, 1e-3);

  const auto& threeMf = report[4];
  EXPECT_EQ(threeMf["parts"], 2);
  EXPECT_NEAR(threeMf["volume_mm3"].get<double>(), 1125.0, 1e-3);

  const auto& glb = report[5];
  EXPECT_EQ(glb["self_intersecting"], true);
  EXPECT_EQ(glb["parts"], 2);
}

TEST_F(Inspect, TextReportNamesEachFinding) {
  writeMesh(test::uvSphereMesh(20.0, 15, 32), dir_ / "sphere.obj");
  const ProgramRun run = inspect(quoted("sphere.obj"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind((dir_ / "sphere.obj").string() + "\n", 0), 0u) << run.out;
  for (const char* line : {"  vertices            482\n", "  faces               512 (64 triangles, 448 quads)\n",
                           "  parts               1\n", "  boundary edges      0\n", "  closed              yes\n",
                           "  orientation         outward\n", "  degenerate faces    0\n", "  self-intersection   no\n"})
    EXPECT_NE(run.out.find(line), std::string::npos) << "missing: " << line << "in:\n" << run.out;
  EXPECT_NE(run.out.find("  volume              "), std::string::npos);
  EXPECT_NE(run.out.find("  area                "), std::string::npos);
  EXPECT_NE(run.out.find("  bounding box        (-20.000, -20.000, -20.000) to (20.000, 20.000, 20.000) mm"),
            std::string::npos)
      << run.out;
}

TEST_F(Inspect, SelfIntersectionTestCanBeSkipped) {
  writeMesh(test::cubeMesh(1.0), dir_ / "cube.stl");
  const ProgramRun run = inspect("--json --no-self-intersections " + quoted("cube.stl"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(nlohmann::json::parse(run.out)[0]["self_intersecting"].is_null());
}

TEST_F(Inspect, AnUnreadableFileGivesStatus2AndNamesIt) {
  writeMesh(test::cubeMesh(1.0), dir_ / "good.stl");
  std::ofstream(dir_ / "bad.obj") << "this is not a mesh\n";
  const ProgramRun run = inspect("--json " + quoted("bad.obj") + " " + quoted("good.stl") + " " + quoted("missing.ply"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("error: " + (dir_ / "bad.obj").string() + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("error: " + (dir_ / "missing.ply").string() + ": "), std::string::npos) << run.err;
  const auto report = nlohmann::json::parse(run.out);  // the good file is still reported
  ASSERT_EQ(report.size(), 3u);
  EXPECT_TRUE(report[0].contains("error"));
  EXPECT_EQ(report[1]["faces"], 12);
  EXPECT_TRUE(report[2].contains("error"));
}

// A 3MF package whose model entry fails its CRC-32 check makes assimp 5.2 abort; with one
// byte in front of the package it used to be read in this process, so the program died.
std::string damagedAndPrefixed(std::string zip) {
  const auto u16 = [&](std::size_t at) { return unsigned(std::uint8_t(zip[at])) | unsigned(std::uint8_t(zip[at + 1])) << 8; };
  const auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  const std::size_t directoryEnd = zip.rfind(std::string("PK\x05\x06", 4));
  if (directoryEnd == std::string::npos) return {};
  std::size_t entry = u32(directoryEnd + 16);
  for (unsigned e = 0; e < u16(directoryEnd + 10); ++e) {
    const std::size_t nameLength = u16(entry + 28);
    if (zip.compare(entry + 46, nameLength, "3D/3dmodel.model") == 0) {
      zip[entry + 16] ^= 1;           // CRC-32 in the central directory
      zip[u32(entry + 42) + 14] ^= 1;  // and in the local header, so that they agree
      return "x" + zip;
    }
    entry += 46 + nameLength + u16(entry + 30) + u16(entry + 32);
  }
  return {};
}

TEST_F(Inspect, ADamaged3mfBehindAPrefixIsOneInputError) {
  writeMesh(test::cubeMesh(10.0), dir_ / "good.3mf");
  std::ifstream good(dir_ / "good.3mf", std::ios::binary);
  const std::string damaged = damagedAndPrefixed({std::istreambuf_iterator<char>(good), std::istreambuf_iterator<char>()});
  ASSERT_FALSE(damaged.empty()) << "the writer's 3MF package has no 3D/3dmodel.model entry";
  std::ofstream(dir_ / "damaged.3mf", std::ios::binary) << damaged;
  std::vector<fs::path> files{dir_ / "damaged.3mf"};
  // The input this crash was first reported with, when the checkout has it.
  if (const fs::path reported = fs::path(BODYMODEL_SHARED_DIR) / "regressions/prefixed-zip-abort.3mf"; fs::exists(reported))
    files.push_back(reported);
  for (const fs::path& file : files) {
    const ProgramRun run = inspect("'" + file.string() + "'");
    EXPECT_EQ(run.status, 2) << file << " (-1: ended by a signal)\n" << run.err;
    EXPECT_EQ(run.err, "error: " + file.string() +
                           ": the file is damaged: assimp's mesh reader crashed on it (abort); "
                           "expected a valid 3MF (zip) or other mesh file\n");
  }
}

TEST_F(Inspect, ATruncatedBinaryStlSaysHowManyTrianglesItsHeaderPromisesAndHolds) {
  writeMesh(test::cubeMesh(10.0), dir_ / "cube.stl");  // 12 triangles: 84 + 12 × 50 bytes
  fs::resize_file(dir_ / "cube.stl", 84 + 7 * 50 + 13);
  const ProgramRun run = inspect(quoted("cube.stl"));
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "error: " + (dir_ / "cube.stl").string() +
                         ": a binary STL whose header promises 12 triangles (684 bytes) holds 7 whole triangles and "
                         "13 bytes of another (447 bytes); the file is truncated: copy or export it again\n");
}

TEST_F(Inspect, NoFileIsAUsageError) {
  const ProgramRun run = inspect("");
  EXPECT_EQ(run.status, 2);
}

}  // namespace
}  // namespace bodymodel
