// Bad photos, rendered by the simulator: each is one Input error that names the photo and says
// what was expected — no grid on the paper, no fish on it, a grid spacing that contradicts the
// body length. (Two blobs and a fish cut by the border: test_silhouette.cpp; missing, unknown,
// empty, truncated and damaged files: test_read_photo.cpp.)
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/silhouette.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;

namespace {
void expectInputError(const std::function<void()>& run, const std::string& photo, const std::vector<std::string>& words) {
  try {
    run();
    FAIL() << "no error for " << photo;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(photo), std::string::npos) << what;
    for (const auto& w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' in: " << what;
  }
}
}  // namespace

TEST(BadPhotos, APhotoWithoutAGridSaysNoGridFound) {
  PhotoRenderOptions render;
  render.gridLevel = render.paperLevel;  // plain paper: the lines are not printed
  const photo::Image image = asImage(renderLateralPhoto(truthBody(), render), "no-grid.png");
  expectInputError([&] { photo::calibrateGrid(image); }, "no-grid.png",
                   {"no grid found on the photo", "expected dark printed grid lines on light paper around the fish"});
}

TEST(BadPhotos, APhotoWithoutAFishSaysNoFishFound) {
  BodyParameters speck = albifronsParameters();  // a 6 mm speck of dirt on the grid, no fish
  speck.lengthMm = 6.0;
  speck.maxHeightMm = 1.5;
  const photo::Image image = asImage(renderLateralPhoto(ParametricBody(speck)), "no-fish.png");
  const photo::GridCalibration c = photo::calibrateGrid(image);  // the grid is fine
  expectInputError([&] { photo::findSilhouette(image, c); }, "no-fish.png",
                   {"no fish found on the photo", "expected one dark fish on the light grid paper"});
}

TEST(BadPhotos, AGridSpacingThatContradictsTheBodyLengthSaysWhichSpacingWouldAgree) {
  PhotoRenderOptions render;
  render.gridMm = 5.0;  // a 5 mm grid, but the recipe says 10 mm (the default)
  const photo::Image image = asImage(renderLateralPhoto(truthBody(), render), "fine-grid.png");
  const photo::GridCalibration c = photo::calibrateGrid(image);
  const photo::Silhouette s = photo::findSilhouette(image, c);
  const double length = photo::silhouetteLengthMm(s);
  std::printf("5 mm grid read as 10 mm: the fish is %.1f mm long on the photo (specimen %.0f mm)\n", length, truthBody().length());
  EXPECT_NEAR(length, 2.0 * truthBody().length(), 4.0);  // twice the fish: the tail filament's last mm are opened away
  expectInputError([&] { photo::checkGridSpacing(image.source, c.gridMm, length, truthBody().length()); }, "fine-grid.png",
                   {"the grid spacing contradicts the body length", "a spacing of 5", "mm would agree", "set photos.grid_mm"});
  // With the right spacing the same photo agrees.
  photo::GridCalibrationOptions right;
  right.gridMm = 5.0;
  const photo::GridCalibration c5 = photo::calibrateGrid(image, right);
  EXPECT_NO_THROW(photo::checkGridSpacing(image.source, 5.0, photo::silhouetteLengthMm(photo::findSilhouette(image, c5)), truthBody().length()));
}
