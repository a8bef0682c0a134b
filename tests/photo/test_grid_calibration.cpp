// Grid calibration on rendered photos with perspective and lens distortion, against the
// renderer's exact mapping: residual, scale, the whole mapping; bad photos.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/grid_calibration.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;

namespace {
struct Measured {
  double rmsPx, worstMappingPx, scaleError, share;
};

// Calibrates a rendered photo and compares with its truth: the largest distance between the
// fitted and the true grid → image mapping over the grid area, and the relative error of a
// 150 mm distance measured through the calibration.
Measured calibrateAndCompare(const PhotoRenderOptions& render, const photo::GridCalibrationOptions& options = {}) {
  const LateralPhoto truth = renderLateralPhoto(truthBody(), render);
  const photo::GridCalibration c = photo::calibrateGrid(asImage(truth), options);
  double worst = 0.0;
  for (double x = 0.0; x <= render.gridWidthMm; x += 5.0)
    for (double z = 0.0; z <= render.gridHeightMm; z += 5.0)
      worst = std::max(worst, (c.gridToImage({x, z}) - truth.gridToImage({x, z})).norm());
  const Eigen::Vector2d a = truth.gridToImage({35.0, 30.0}), b = truth.gridToImage({185.0, 30.0});
  const double measured = (c.imageToGrid(b) - c.imageToGrid(a)).norm();
  const Measured m{c.rmsPx, worst, measured / 150.0 - 1.0, c.shareUsed()};
  std::printf("seed %llu k1 %+.3f perspective %.3f: rms %.3f px (%.4f mm, max %.3f px), %d of %d intersections, "
              "k1 %.5f, mapping error <= %.3f px, scale error %+.4f %%\n",
              static_cast<unsigned long long>(render.seed), render.radialK1, render.perspective, c.rmsPx, c.rmsMm, c.maxPx,
              c.intersectionsUsed, c.intersectionsFound, c.k1, worst, 100.0 * m.scaleError);
  return m;
}
}  // namespace

TEST(GridCalibration, MeetsTheResidualAndScaleTargetsOnSeveralSeeds) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    PhotoRenderOptions render;
    render.seed = seed;
    const Measured m = calibrateAndCompare(render);
    EXPECT_LE(m.rmsPx, 0.3) << "seed " << seed;
    EXPECT_LE(std::abs(m.scaleError), 0.001) << "seed " << seed;
    EXPECT_LE(m.worstMappingPx, 0.5) << "seed " << seed;
    EXPECT_GE(m.share, 0.9) << "seed " << seed;
  }
}

TEST(GridCalibration, StrongerPerspectiveAndDistortionColourSixteenBit) {
  PhotoRenderOptions render;
  render.seed = 11;
  render.perspective = 0.025;
  render.radialK1 = -0.02;
  render.colour = true;
  render.bitDepth = 16;
  const Measured m = calibrateAndCompare(render);
  EXPECT_LE(m.rmsPx, 0.3);
  EXPECT_LE(std::abs(m.scaleError), 0.001);
  EXPECT_LE(m.worstMappingPx, 0.5);
  render.seed = 12;
  render.radialK1 = 0.015;  // pincushion
  const Measured p = calibrateAndCompare(render);
  EXPECT_LE(p.rmsPx, 0.3);
  EXPECT_LE(std::abs(p.scaleError), 0.001);
}

TEST(GridCalibration, AGridTurnedInThePhotoAndCutByItsBorder) {
  // The camera turned by 8°: the grid's ends leave the photo, so the numbering's origin is
  // not the grid's corner; the fitted mapping equals the truth up to whole grid steps.
  PhotoRenderOptions render;
  render.seed = 51;
  render.cameraRollDeg = 8.0;
  const LateralPhoto truth = renderLateralPhoto(truthBody(), render);
  const photo::GridCalibration c = photo::calibrateGrid(asImage(truth));
  const Eigen::Matrix3d pixelToGrid = truth.gridToPixel.inverse();
  const auto truthGrid = [&](const Eigen::Vector2d& px) { return applyHomography(pixelToGrid, truth.lens.undistort(px)); };
  const Eigen::Vector2d offset = (truthGrid(c.gridToImage({0.0, 0.0})) / render.gridMm).array().round().matrix() * render.gridMm;
  double worst = 0.0;
  int inside = 0;
  for (double x = 0.0; x <= render.gridWidthMm; x += 5.0)
    for (double z = 0.0; z <= render.gridHeightMm; z += 5.0) {
      const Eigen::Vector2d p = truth.gridToImage({x, z});
      if (p.x() < 0 || p.y() < 0 || p.x() > truth.width - 1 || p.y() > truth.height - 1) continue;
      worst = std::max(worst, (c.gridToImage(Eigen::Vector2d(x, z) - offset) - p).norm());
      ++inside;
    }
  std::printf("roll 8 deg: rms %.3f px, %d of %d intersections, %d + %d lines, mapping error <= %.3f px over %d grid points\n", c.rmsPx,
              c.intersectionsUsed, c.intersectionsFound, c.linesAlong, c.linesAcross, worst, inside);
  EXPECT_LE(c.rmsPx, 0.3);
  EXPECT_LE(worst, 0.5);
  EXPECT_NEAR(c.pxPerMm, 10.0, 0.3);
}

TEST(GridCalibration, AHomographyAloneCannotAbsorbTheLensButTheCentralGridHelps) {
  PhotoRenderOptions render;
  render.seed = 21;
  render.radialK1 = -0.02;
  photo::GridCalibrationOptions plain;
  plain.radialDistortion = false;
  const LateralPhoto truth = renderLateralPhoto(truthBody(), render);
  const photo::GridCalibration all = photo::calibrateGrid(asImage(truth), plain);
  plain.centralFraction = 0.5;
  const photo::GridCalibration central = photo::calibrateGrid(asImage(truth), plain);
  const photo::GridCalibration withLens = photo::calibrateGrid(asImage(truth));
  std::printf("k1 -0.02: homography only rms %.3f px (%d points), central half %.3f px (%d points), with k1 %.3f px\n", all.rmsPx,
              all.intersectionsUsed, central.rmsPx, central.intersectionsUsed, withLens.rmsPx);
  EXPECT_GT(all.rmsPx, 0.3);
  EXPECT_LT(central.rmsPx, all.rmsPx);
  EXPECT_LT(withLens.rmsPx, central.rmsPx);
  EXPECT_NEAR(withLens.k1, -0.02, 0.002);
  EXPECT_NEAR(withLens.pxPerMm, 10.0, 0.3);
}

TEST(GridCalibration, NoGridIsAnInputErrorNamingThePhoto) {
  photo::Image blank;
  blank.source = "blank.png";
  blank.width = 400;
  blank.height = 300;
  blank.grey.assign(400 * 300, 0.85f);
  for (std::size_t i = 0; i < blank.grey.size(); ++i) blank.grey[i] += 0.01f * static_cast<float>((i * 2654435761u) % 7) / 7.0f;
  try {
    photo::calibrateGrid(blank);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("blank.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no grid found"), std::string::npos) << e.what();
  }
}

TEST(GridCalibration, AGridSpacingThatContradictsTheBodyLengthIsAnInputError) {
  EXPECT_NO_THROW(photo::checkGridSpacing("p.png", 10.0, 193.0, 190.0));
  try {
    photo::checkGridSpacing("p.png", 10.0, 380.0, 190.0);  // the grid was 5 mm
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    const std::string what = e.what();
    EXPECT_NE(what.find("p.png"), std::string::npos) << what;
    EXPECT_NE(what.find("contradicts the body length"), std::string::npos) << what;
    EXPECT_NE(what.find("5 mm would agree"), std::string::npos) << what;
  }
}
