// The camera model: projection through a 3×4 matrix and the wireframe overlay.
#include <gtest/gtest.h>

#include <filesystem>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/camera.hpp"

namespace bodymodel::tracking {
namespace {

// A camera 500 mm above the origin looking down −z: f = 1000 px, principal point (320, 240).
// Image columns along +x, rows along −y (seen from above).
ProjectionMatrix topCamera() {
  Eigen::Matrix3d k;
  k << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> rt;
  rt << 1, 0, 0, 0,  //
      0, -1, 0, 0,   //
      0, 0, -1, 500;
  return k * rt;
}

TEST(Camera, ProjectsThroughThePinholeModel) {
  const ProjectionMatrix p = topCamera();
  EXPECT_TRUE(projectPoint(p, {0, 0, 0})->isApprox(Eigen::Vector2d(320, 240)));
  // 50 mm along +x at 500 mm depth: 100 px right; +y goes up the image.
  EXPECT_TRUE(projectPoint(p, {50, 0, 0})->isApprox(Eigen::Vector2d(420, 240)));
  EXPECT_TRUE(projectPoint(p, {0, 25, 0})->isApprox(Eigen::Vector2d(320, 190)));
  // Closer points look farther from the centre: 250 mm from the camera.
  EXPECT_TRUE(projectPoint(p, {50, 0, 250})->isApprox(Eigen::Vector2d(520, 240)));
  EXPECT_FALSE(projectPoint(p, {0, 0, 600}).has_value());  // behind the camera
}

TEST(Camera, DrawsTheEdgesWhereTheyProjectAndNothingElse) {
  Mesh square;
  square.vertices = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}};
  square.faces = {{0, 1, 2, 3}};
  RgbImage image{640, 480, std::vector<std::uint8_t>(640 * 480 * 3, 0)};
  drawWireframe(image, square, topCamera(), {{0, 255, 0}, 1});
  const auto green = [&](int col, int row) { return image.rgb[(static_cast<std::size_t>(row) * 640 + col) * 3 + 1]; };
  // The square's edges are the lines x = 220 and 420, y = 140 and 340 (pixels).
  EXPECT_GT(green(220, 240), 100);
  EXPECT_GT(green(420, 200), 100);
  EXPECT_GT(green(300, 140), 100);
  EXPECT_GT(green(300, 340), 100);
  EXPECT_EQ(green(320, 240), 0);  // inside
  EXPECT_EQ(green(100, 100), 0);  // outside
  EXPECT_EQ(image.rgb[(240 * 640 + 220) * 3], 0);  // red untouched
}

TEST(Camera, PngRoundTripAndErrors) {
  const auto path = std::filesystem::temp_directory_path() / "bodymodel-camera-test.png";
  RgbImage image{4, 3, {}};
  for (int i = 0; i < 4 * 3 * 3; ++i) image.rgb.push_back(static_cast<std::uint8_t>(i * 7));
  writePng(image, path);
  const RgbImage back = readPng(path);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, image.rgb);
  std::filesystem::remove(path);
  EXPECT_THROW(readPng(path), Error);
}

}  // namespace
}  // namespace bodymodel::tracking
