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

// A 640×480 frame: the side view in the top half (origin at pixel (100, 120), 2 px/mm), the
// bottom view in the lower half (origin at (100, 360), 2 px/mm).
TwoViewCamera twoViewRig() {
  TwoViewCamera c;
  c.side = {2.0, {100, 120}};
  c.bottom = {2.0, {100, 360}};
  return c;
}

TEST(Camera, TwoViewProjectsTheSideAndTheBottomOrthographically) {
  const TwoViewCamera c = twoViewRig();
  const ProjectionMatrix side = sideViewMatrix(c), bottom = bottomViewMatrix(c);
  const Eigen::Vector3d p(50, 10, 20);
  // Side: columns along +x, rows up with +z; y (depth) does not matter.
  EXPECT_TRUE(projectPoint(side, p)->isApprox(Eigen::Vector2d(200, 80)));
  EXPECT_TRUE(projectPoint(side, {50, -300, 20})->isApprox(Eigen::Vector2d(200, 80)));
  // Bottom: columns along +x, rows down with +y (the fish's right); z does not matter.
  EXPECT_TRUE(projectPoint(bottom, p)->isApprox(Eigen::Vector2d(200, 380)));
  EXPECT_TRUE(projectPoint(bottom, {50, 10, -40})->isApprox(Eigen::Vector2d(200, 380)));
  // Orthographic: every point is "in front".
  EXPECT_TRUE(projectPoint(side, {0, 0, 1e4}).has_value());
  TwoViewCamera bad = c;
  bad.bottom.pxPerMm = 0;
  EXPECT_THROW(bottomViewMatrix(bad), Error);
}

TEST(Camera, TwoViewDrawsTheBodyInBothHalvesOfTheFrame) {
  // A 100 mm box along x, 20 mm wide (y) and 40 mm high (z), its near corner at the origin.
  Mesh box;
  box.vertices = {{0, 0, 0}, {100, 0, 0}, {100, 20, 0}, {0, 20, 0}, {0, 0, 40}, {100, 0, 40}, {100, 20, 40}, {0, 20, 40}};
  box.faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  RgbImage image{640, 480, std::vector<std::uint8_t>(640 * 480 * 3, 0)};
  drawWireframe(image, box, twoViewRig(), {{0, 255, 0}, 1});
  const auto green = [&](int col, int row) { return image.rgb[(static_cast<std::size_t>(row) * 640 + col) * 3 + 1]; };
  // Side view: the rectangle x ∈ [100, 300] px, rows 120 (z = 0) up to 40 (z = 40 mm).
  EXPECT_GT(green(200, 120), 100);
  EXPECT_GT(green(200, 40), 100);
  EXPECT_GT(green(100, 80), 100);
  EXPECT_GT(green(300, 80), 100);
  EXPECT_EQ(green(200, 80), 0);  // inside the side view's rectangle
  // Bottom view: x ∈ [100, 300] px, rows 360 (y = 0) down to 400 (y = 20 mm).
  EXPECT_GT(green(200, 360), 100);
  EXPECT_GT(green(200, 400), 100);
  EXPECT_EQ(green(200, 380), 0);
  EXPECT_EQ(green(200, 240), 0);  // between the views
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
