// `bodymodel pose`: a build's tracking.json posed from the command line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/program_run.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/tracking/camera.hpp"
#include "bodymodel/tracking/tracking_json.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;
using test::runProgram;

class PoseCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: CTest runs each test in a process of its own, side by side.
    dir_ = fs::temp_directory_path() / ("bodymodel-pose-command-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const auto run = runProgram("build " + (fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml").string() +
                                " -o " + (dir_ / "build").string() + " --quiet");
    ASSERT_EQ(run.status, 0) << run.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string tracking() { return (dir_ / "build" / "tracking.json").string(); }
  static fs::path dir_;
};
fs::path PoseCommand::dir_;

TEST_F(PoseCommand, ZeroDofWritesTheRestMesh) {
  const auto run = runProgram("pose " + tracking() + " --dof x=0 -o " + (dir_ / "rest.obj").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const Mesh posed = readMesh(dir_ / "rest.obj"), rest = readMesh(dir_ / "build" / "low-15x6.obj");
  ASSERT_EQ(posed.vertices.size(), rest.vertices.size());
  for (std::size_t i = 0; i < rest.vertices.size(); ++i) EXPECT_LT((posed.vertices[i] - rest.vertices[i]).norm(), 1e-6);
}

TEST_F(PoseCommand, LengthGivesTheBodyLengthAndDofMove) {
  auto run = runProgram("pose " + tracking() + " --dof x=0 --length 150 -o " + (dir_ / "l150.ply").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const Mesh m150 = readMesh(dir_ / "l150.ply");
  EXPECT_NEAR(m150.vertices.back().x(), 150.0, 1e-4);  // the tail tip; the snout stays at the origin
  run = runProgram("pose " + tracking() + " --dof x=5,y=-2,z=3,yaw=90 --scale 1.1 -o " + (dir_ / "yaw.obj").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const Mesh yaw = readMesh(dir_ / "yaw.obj");
  const tracking::TrackingModel model = tracking::readTrackingJson(fs::path(tracking()));
  EXPECT_NEAR(yaw.vertices.back().y(), -2 + 1.1 * model.lengthMm, 1e-4);
  EXPECT_NEAR(yaw.vertices.back().x(), 5 - 1.1 * model.tailTip.y(), 1e-4);
}

TEST_F(PoseCommand, ASequenceOfKeyFieldsIsInterpolatedPosedAndWrittenIntoAFolder) {
  // Keys every 8 fields; without the filter the dense DOF pass exactly through them.
  std::ofstream(dir_ / "keys.csv") << "field,x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0,0\n8,5,0,0,10,0,0,3,0\n"
                                      "16,10,0,0,20,0,0,6,1\n24,15,0,0,30,0,0,3,0\n";
  const fs::path out = dir_ / "sequence";
  auto run = runProgram("pose " + tracking() + " --sequence " + (dir_ / "keys.csv").string() + " --no-filter --sequence-mesh ply -o " +
                        out.string());
  ASSERT_EQ(run.status, 0) << run.out;
  for (const char* file : {"dof.csv", "vertices.npy", "motion.gltf", "field-00000.ply", "field-00024.ply"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_FALSE(fs::exists(out / "field-00025.ply"));
  const Mesh key = readMesh(out / "field-00016.ply");
  run = runProgram("pose " + tracking() + " --dof x=10,yaw=20,lateral=6,dv=1 -o " + (dir_ / "key16.ply").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const Mesh single = readMesh(dir_ / "key16.ply");
  ASSERT_EQ(key.vertices.size(), single.vertices.size());
  for (std::size_t i = 0; i < key.vertices.size(); ++i) EXPECT_LT((key.vertices[i] - single.vertices[i]).norm(), 1e-5);
  // Bad sequences are input errors naming the line, and nothing is written.
  std::ofstream(dir_ / "bad.csv") << "field,x,y,z,yaw,pitch,roll,lateral,dv\n0,0,0,0,0,0,0,0,0\n8,nan,0,0,0,0,0,0,0\n";
  run = runProgram("pose " + tracking() + " --sequence " + (dir_ / "bad.csv").string() + " -o " + (dir_ / "bad").string());
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_NE(run.out.find("bad.csv:3"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  run = runProgram("pose " + tracking() + " --sequence " + (dir_ / "keys.csv").string() + " --dof x=1 -o " + (dir_ / "both").string());
  EXPECT_EQ(run.status, 2) << run.out;
}

TEST_F(PoseCommand, TablesAndOverlayAreWrittenWhenAsked) {
  tracking::RgbImage frame{200, 100, std::vector<std::uint8_t>(200 * 100 * 3, 10)};
  tracking::writePng(frame, dir_ / "frame.png");
  // Seen from above: 1 px per mm, the snout at column 5, row 50.
  const std::string camera = "1,0,0,5,0,-1,0,50,0,0,0,1";
  const auto run = runProgram("pose " + tracking() + " --dof lateral=20 -o " + (dir_ / "bent.obj").string() + " --tables " +
                              (dir_ / "tables").string() + " --camera " + camera + " --overlay " + (dir_ / "frame.png").string() +
                              " --overlay-out " + (dir_ / "overlay.png").string());
  ASSERT_EQ(run.status, 0) << run.out;
  std::ifstream faces(dir_ / "tables" / "faces.csv");
  std::string header;
  std::getline(faces, header);
  EXPECT_EQ(header, "index,x_mm,y_mm,z_mm,nx,ny,nz,area_mm2,station_x_mm,angle_deg");
  EXPECT_TRUE(fs::exists(dir_ / "tables" / "nodes.csv"));
  const tracking::RgbImage overlay = tracking::readPng(dir_ / "overlay.png");
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < overlay.rgb.size(); ++i) drawn += overlay.rgb[i] != 10;
  EXPECT_GT(drawn, 500u);
}

TEST_F(PoseCommand, TwoViewOverlayDrawsTheSideAndTheBottomView) {
  tracking::RgbImage frame{240, 160, std::vector<std::uint8_t>(240 * 160 * 3, 10)};
  tracking::writePng(frame, dir_ / "frame.png");
  // 1 px per mm; the side view's origin at (20, 40), the bottom view's at (20, 120).
  const auto run = runProgram("pose " + tracking() + " --dof x=0 -o " + (dir_ / "rest.obj").string() + " --two-view 1,20,40,1,20,120" +
                              " --overlay " + (dir_ / "frame.png").string() + " --overlay-out " + (dir_ / "two.png").string());
  ASSERT_EQ(run.status, 0) << run.out;
  const tracking::RgbImage overlay = tracking::readPng(dir_ / "two.png");
  // Drawn pixels in each half of the frame, and none in the band between the views (the
  // sample is about 20 mm high and 12 mm wide: side rows 30–50, bottom rows 114–126).
  std::size_t top = 0, bottom = 0, between = 0;
  for (int row = 0; row < 160; ++row)
    for (int col = 0; col < 240; ++col) {
      const bool drawn = overlay.rgb[(static_cast<std::size_t>(row) * 240 + col) * 3] != 10;
      (row < 70 ? top : row < 95 ? between : bottom) += drawn;
    }
  EXPECT_GT(top, 300u);
  EXPECT_GT(bottom, 300u);
  EXPECT_EQ(between, 0u);
  auto bad = runProgram("pose " + tracking() + " --dof x=0 -o " + (dir_ / "b.obj").string() +
                        " --two-view 1,20,40,-1,20,120 --overlay " + (dir_ / "frame.png").string() + " --overlay-out " +
                        (dir_ / "b.png").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("scale must be positive"), std::string::npos) << bad.out;
  bad = runProgram("pose " + tracking() + " --dof x=0 -o " + (dir_ / "b.obj").string() + " --two-view 1,2,3 --camera " +
                   "1,0,0,0,0,1,0,0,0,0,0,1 --overlay a.png --overlay-out b.png");
  EXPECT_EQ(bad.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "b.obj"));
}

TEST_F(PoseCommand, BadArgumentsAreErrorsThatSayWhat) {
  const std::string out = " -o " + (dir_ / "bad.obj").string();
  auto run = runProgram("pose " + tracking() + " --dof yaw=1,wiggle=2" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("no DOF or axis 'wiggle'"), std::string::npos) << run.out;
  run = runProgram("pose " + tracking() + " --dof yaw=abc" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("'abc' is not a number"), std::string::npos) << run.out;
  run = runProgram("pose " + tracking() + " --dof x=1 --scale 2 --length 100" + out);
  EXPECT_EQ(run.status, 2);
  run = runProgram("pose " + (dir_ / "build" / "curves.json").string() + " --dof x=1" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("not a tracking.json"), std::string::npos) << run.out;
  run = runProgram("pose " + tracking() + " --dof lateral=500" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("bending part"), std::string::npos) << run.out;
  run = runProgram("pose " + tracking() + " --dof x=1 --camera 1,0,0,0,0,1,0,0,0,0,0,1 --overlay " +
                   (dir_ / "missing.png").string() + " --overlay-out " + (dir_ / "o.png").string() + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("missing.png"), std::string::npos) << run.out;
  run = runProgram("pose " + tracking() + " --dof x=1 --camera 1,2,3 --overlay a.png --overlay-out b.png" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.out.find("12 numbers"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir_ / "bad.obj"));  // an error writes nothing
}

TEST_F(PoseCommand, HelpExplainsTheCommand) {
  const auto run = runProgram("help pose");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("--dof"), std::string::npos);
  EXPECT_NE(run.out.find("--length"), std::string::npos);
}

}  // namespace
}  // namespace bodymodel
