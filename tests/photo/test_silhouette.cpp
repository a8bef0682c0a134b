// The fish's silhouette on rendered photos against the renderer's outline: mean boundary
// error in pixels both ways, the outline in mm, on side and top (dorsal) photos; no fish, two
// blobs, a fish cut by the border.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/silhouette.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;

namespace {
struct Boundary {
  double detectedToTruth, truthToDetected, worstMm;
};

Boundary segmentAndCompare(const PhotoRenderOptions& render, const char* what) {
  const LateralPhoto truth = renderLateralPhoto(truthBody(), render);
  const photo::Image image = asImage(truth);
  const photo::GridCalibration c = photo::calibrateGrid(image);
  const photo::Silhouette s = photo::findSilhouette(image, c);
  // Truth → detected over the body except the last 3 mm of the tail filament (under a line
  // width high: the opening that removes the grid lines removes it too).
  std::vector<Eigen::Vector2d> truthPoints;
  for (const auto& p : truthBody().lateralOutline(400))
    if (p.x() < truthBody().length() - 3.0) truthPoints.push_back(truth.bodyToImage(p));
  Boundary b{meanDistance(s.outlinePx, truth.outlinePx), meanDistance(truthPoints, s.outlinePx), 0.0};
  // The outline in grid mm against the truth placed on the grid.
  std::vector<Eigen::Vector2d> truthMm;
  for (const auto& p : truthBody().lateralOutline()) truthMm.push_back(applyHomography(truth.bodyToGrid, p));
  for (const auto& q : s.outlineMm) b.worstMm = std::max(b.worstMm, distanceToPolygon(q, truthMm));
  std::printf("%s seed %llu: %zu outline points (%d %% sub-pixel, %d left out on grid lines), mean error %.3f px "
              "(truth -> outline %.3f px), worst %.3f mm\n",
              what, static_cast<unsigned long long>(render.seed), s.outlinePx.size(), s.refinedPercent, s.onGridLines, b.detectedToTruth,
              b.truthToDetected, b.worstMm);
  return b;
}

LateralPhoto withExtraDarkBlob(LateralPhoto p) {
  cv::Mat m(p.height, p.width, CV_16UC1, p.samples.data());
  // A second dark object a third the size of the fish (another fish, a lost lens cap) below it.
  cv::ellipse(m, cv::Point(p.width / 2, p.height - 95), cv::Size(520, 55), 0, 0, 360, cv::Scalar(40), cv::FILLED);
  return p;
}
}  // namespace

TEST(Silhouette, MeanBoundaryErrorIsUnderOnePixelOnSeveralSeeds) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    PhotoRenderOptions render;
    render.seed = seed;
    const Boundary b = segmentAndCompare(render, "grey 8-bit");
    EXPECT_LE(b.detectedToTruth, 1.0) << "seed " << seed;
    EXPECT_LE(b.truthToDetected, 1.0) << "seed " << seed;
    EXPECT_LE(b.worstMm, 0.5) << "seed " << seed;  // 5 px anywhere, the tail tip included
  }
}

TEST(Silhouette, HoldsOnColourSixteenBitStrongLightAndShadow) {
  PhotoRenderOptions render;
  render.seed = 31;
  render.colour = true;
  render.bitDepth = 16;
  render.lightFalloff = 0.35;
  render.shadowStrength = 0.2;
  render.palePatches = 8;
  const Boundary b = segmentAndCompare(render, "colour 16-bit, strong light falloff and shadow, 8 pale patches");
  EXPECT_LE(b.detectedToTruth, 1.0);
  EXPECT_LE(b.truthToDetected, 1.0);
}

TEST(Silhouette, MeanBoundaryErrorIsUnderOnePixelOnADorsalPhoto) {
  for (std::uint64_t seed : {1, 2}) {
    PhotoRenderOptions render;
    render.seed = seed;
    const LateralPhoto truth = renderDorsalPhoto(truthBody(), render);
    const photo::Image image = asImage(truth, "dorsal.png");
    const photo::GridCalibration c = photo::calibrateGrid(image);
    const photo::Silhouette s = photo::findSilhouette(image, c);
    // Truth → detected where the fish is at least 1 mm wide (the opening that removes the
    // 0.3 mm grid lines, 9 px, removes the thinner tail too: its last ~11 mm).
    std::vector<Eigen::Vector2d> truthPoints;
    double openedFromMm = truthBody().length();
    for (const auto& p : truthBody().dorsalOutline(400)) {
      if (2.0 * std::abs(p.y()) >= 1.0 || p.x() < 20.0)
        truthPoints.push_back(truth.bodyToImage(p));
      else
        openedFromMm = std::min(openedFromMm, p.x());
    }
    const double detectedToTruth = meanDistance(s.outlinePx, truth.outlinePx), truthToDetected = meanDistance(truthPoints, s.outlinePx);
    std::printf("dorsal seed %llu: %zu outline points, mean error %.3f px (truth -> outline %.3f px, from the snout to x = %.1f mm), "
                "calibration rms %.3f px, %d of %d intersections\n",
                static_cast<unsigned long long>(seed), s.outlinePx.size(), detectedToTruth, truthToDetected, openedFromMm, c.rmsPx,
                c.intersectionsUsed, c.intersectionsFound);
    EXPECT_LE(detectedToTruth, 1.0) << "seed " << seed;
    EXPECT_LE(truthToDetected, 1.0) << "seed " << seed;
    EXPECT_LE(c.rmsPx, 0.3) << "seed " << seed;
  }
}

TEST(Silhouette, NoFishIsAnInputErrorNamingThePhoto) {
  photo::Image paper;
  paper.source = "empty-paper.png";
  paper.width = 300;
  paper.height = 200;
  paper.grey.assign(300 * 200, 0.9f);
  try {
    photo::findSilhouettePx(paper);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("empty-paper.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no fish found"), std::string::npos) << e.what();
  }
}

TEST(Silhouette, TwoBlobsAreAnInputError) {
  const LateralPhoto two = withExtraDarkBlob(renderLateralPhoto(truthBody()));
  try {
    photo::findSilhouettePx(asImage(two, "two.png"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("two.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("two dark blobs"), std::string::npos) << e.what();
  }
}

TEST(Silhouette, AFishCutByTheImageBorderIsAnInputError) {
  PhotoRenderOptions render;
  render.gridWidthMm = 150.0;  // the 190 mm fish does not fit
  try {
    photo::findSilhouettePx(asImage(renderLateralPhoto(truthBody(), render), "cut.png"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("cut.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut by the image border"), std::string::npos) << e.what();
  }
}
