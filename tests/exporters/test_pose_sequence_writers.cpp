// The outputs of a posed sequence: dense DOF CSV, NPY of every field's vertices, one mesh per
// field and a glTF of the motion, all agreeing with poseFields.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/pose_sequence_writers.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/tracking/model_from_build.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

const tracking::TrackingModel& lowModel() {
  static const BodyModel body = build(recipeFromInputs({fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml"}));
  static const tracking::TrackingModel m = tracking::makeTrackingModel(body, body.low);
  return m;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

tracking::DofMatrix threeFields() {
  tracking::DofMatrix dof(3, tracking::kDofCount);
  dof << 0, 0, 0, 0, 0, 0, 0, 0,  //
      5, 1, -2, 10, 5, 0, 8, -3,    //
      10, 2, -4, 20, 10, 0, 16, -6;
  return dof;
}

TEST(PoseSequenceWriters, EveryOutputAgreesWithThePoses) {
  const fs::path dir = fs::temp_directory_path() / ("bodymodel-sequence-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  const auto& m = lowModel();
  const tracking::DofMatrix dof = threeFields();
  const auto written = writePoseSequence(m, {0, 8, 16}, dof, dir);
  EXPECT_EQ(written, (std::vector<std::string>{"dof.csv", "vertices.npy", "field-00000.obj", "field-00001.obj", "field-00002.obj",
                                              "motion.gltf", "motion.bin"}));
  const std::vector<double> posed = tracking::poseFields(m, dof);
  // NPY: the header says (3, 86, 3) float64 C order; the data are the poses, bit for bit.
  const std::string npy = bytesOf(dir / "vertices.npy");
  ASSERT_EQ(npy.substr(0, 6), "\x93NUMPY");
  const std::size_t headerLength = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9]) << 8;
  EXPECT_EQ((10 + headerLength) % 64, 0u);
  EXPECT_NE(npy.find("'shape': (3, 86, 3)"), std::string::npos);
  EXPECT_NE(npy.find("'descr': '<f8'"), std::string::npos);
  ASSERT_EQ(npy.size(), 10 + headerLength + posed.size() * 8);
  EXPECT_EQ(std::memcmp(npy.data() + 10 + headerLength, posed.data(), posed.size() * 8), 0);
  // One mesh per field (read back in float32 by the mesh reader: ~1e-5 mm at 200 mm).
  const Mesh field2 = readMesh(dir / "field-00002.obj");
  ASSERT_EQ(field2.vertices.size(), m.nodeCount());
  for (std::size_t i = 0; i < m.nodeCount(); ++i)
    EXPECT_LT((field2.vertices[i] - Eigen::Vector3d(posed[(2 * 86 + i) * 3], posed[(2 * 86 + i) * 3 + 1], posed[(2 * 86 + i) * 3 + 2])).norm(), 1e-4);
  // The dense DOF.
  const std::string csv = bytesOf(dir / "dof.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "field,x,y,z,yaw,pitch,roll,lateral,dv");
  EXPECT_NE(csv.find("\n16,10,2,-4,20,10,0,16,-6\n"), std::string::npos);
  // glTF: three morph targets, one weight animation at 59.94 fields/s, a buffer of the stated size.
  const auto gltf = nlohmann::json::parse(bytesOf(dir / "motion.gltf"));
  EXPECT_EQ(gltf["meshes"][0]["primitives"][0]["targets"].size(), 3u);
  EXPECT_EQ(gltf["buffers"][0]["byteLength"].get<std::size_t>(), fs::file_size(dir / "motion.bin"));
  const auto& times = gltf["accessors"][gltf["animations"][0]["samplers"][0]["input"].get<std::size_t>()];
  EXPECT_EQ(times["count"], 3);
  EXPECT_NEAR(times["max"][0].get<double>(), 16 / 59.94, 1e-6);
  EXPECT_EQ(readMesh(dir / "motion.gltf").vertices.size(), m.nodeCount());  // assimp reads it
  fs::remove_all(dir);
}

TEST(PoseSequenceWriters, LongSequencesKeepTheGltfSmallAndBadInputWritesNothing) {
  const fs::path dir = fs::temp_directory_path() / "bodymodel-sequence-test-long";
  fs::remove_all(dir);
  tracking::DofMatrix dof = tracking::DofMatrix::Zero(1000, tracking::kDofCount);
  std::vector<double> fields(1000);
  for (int f = 0; f < 1000; ++f) {
    fields[static_cast<std::size_t>(f)] = f;
    dof(f, 3) = 0.1 * f;
  }
  PoseSequenceOptions o;
  o.meshExtension.clear();
  o.gltfMaxTargets = 100;
  writePoseSequence(lowModel(), fields, dof, dir, o);
  const auto gltf = nlohmann::json::parse(bytesOf(dir / "motion.gltf"));
  EXPECT_EQ(gltf["meshes"][0]["primitives"][0]["targets"].size(), 100u);  // every 10th field
  EXPECT_FALSE(fs::exists(dir / "field-00000.obj"));
  fs::remove_all(dir);
  dof(500, 6) = std::nan("");
  EXPECT_THROW(writePoseSequence(lowModel(), fields, dof, dir, o), Error);
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_THROW(writePoseSequence(lowModel(), {1, 2}, dof, dir, o), Error);
}

}  // namespace
}  // namespace bodymodel
