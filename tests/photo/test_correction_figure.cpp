// The before/after figure: its size, its marks where they belong (an "after" outline that
// matches the silhouette lies on it, a displaced "before" does not), the residual vectors,
// and the same bytes for the same inputs.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/photo/correction_figure.hpp"
#include "bodymodel/photo/silhouette.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;

namespace {
struct Scene {
  LateralPhoto rendered;
  photo::Image image;
  photo::GridCalibration calibration;
  photo::Silhouette silhouette;
  std::vector<Eigen::Vector2d> truthMm, displacedMm;
};

const Scene& scene() {
  static const Scene made = [] {
    Scene s;
    s.rendered = renderLateralPhoto(truthBody());
    s.image = asImage(s.rendered, "lateral.png");
    s.calibration = photo::calibrateGrid(s.image);
    s.silhouette = photo::findSilhouette(s.image, s.calibration);
    // The model after a perfect correction is the true outline; before it, a cast whose trunk
    // is bent (the tail 6 mm up) and whose belly hangs 2 mm low around x = 25–60 mm.
    for (const auto& p : truthBody().lateralOutline(400)) {
      s.truthMm.push_back(applyHomography(s.rendered.bodyToGrid, p));
      Eigen::Vector2d d = p;
      if (p.x() > 50.0) d.y() += 6.0 * std::pow((p.x() - 50.0) / 140.0, 3.0);
      if (p.y() < 0.0 && p.x() > 25.0 && p.x() < 60.0) d.y() -= 2.0 * std::pow(std::sin((p.x() - 25.0) / 35.0 * M_PI), 2.0);
      s.displacedMm.push_back(applyHomography(s.rendered.bodyToGrid, d));
    }
    return s;
  }();
  return made;
}

struct MarkCount {
  int pixels = 0;        // figure pixels of the mark's colour in the photo panel
  int onSilhouette = 0;  // ... within `withinPx` figure pixels of the silhouette
  int inside = 0;        // ... inside it
};

MarkCount count(const cv::Mat& figure, const photo::CorrectionFigure& f, const unsigned char (&bgr)[3], double withinPx = 2.0) {
  std::vector<Eigen::Vector2d> silhouette;
  std::vector<cv::Point2f> polygon;
  for (const auto& p : scene().silhouette.outlinePx) {
    silhouette.push_back((p.array() + 0.5) * f.scale - 0.5);
    polygon.emplace_back(static_cast<float>(silhouette.back().x()), static_cast<float>(silhouette.back().y()));
  }
  MarkCount m;
  for (int r = 0; r < f.photoHeight; ++r)
    for (int c = 0; c < f.width; ++c) {
      const cv::Vec3b v = figure.at<cv::Vec3b>(r, c);
      if (v[0] != bgr[0] || v[1] != bgr[1] || v[2] != bgr[2]) continue;
      ++m.pixels;
      if (distanceToPolygon(Eigen::Vector2d(c, r), silhouette) <= withinPx) ++m.onSilhouette;
      if (cv::pointPolygonTest(polygon, cv::Point2f(static_cast<float>(c), static_cast<float>(r)), false) > 0) ++m.inside;
    }
  return m;
}
}  // namespace

TEST(CorrectionFigure, ShowsTheAfterOutlineOnTheSilhouetteAndTheDisplacedBeforeOutlineOffIt) {
  const Scene& s = scene();
  const photo::CorrectionFigure f =
      photo::renderCorrectionFigure(s.image, s.calibration, s.silhouette.outlinePx, s.displacedMm, s.truthMm);
  ASSERT_FALSE(f.png.empty());
  EXPECT_EQ(f.png.substr(1, 3), "PNG");
  EXPECT_EQ(f.width, 1600);                     // 2260 px downscaled to the default width
  EXPECT_EQ(f.photoHeight, 467);                // 660 · 1600 / 2260
  EXPECT_GT(f.height, f.photoHeight + 100);     // the legend strip
  EXPECT_NEAR(f.scale, 1600.0 / 2260.0, 1e-12);
  const cv::Mat figure = cv::imdecode(cv::Mat(1, static_cast<int>(f.png.size()), CV_8UC1, const_cast<char*>(f.png.data())), cv::IMREAD_COLOR);
  ASSERT_EQ(figure.cols, f.width);
  ASSERT_EQ(figure.rows, f.height);

  using Colours = photo::CorrectionFigureColours;
  const MarkCount after = count(figure, f, Colours::after), before = count(figure, f, Colours::before);
  const MarkCount silhouette = count(figure, f, Colours::silhouette, 3.0), residual = count(figure, f, Colours::residual);
  std::printf("after: %d px, %.1f %% on the silhouette, %.1f %% inside; before: %d px, %.1f %% on it, %.1f %% inside; "
              "silhouette %d px; residual marks %d px (%d intersections)\n",
              after.pixels, 100.0 * after.onSilhouette / after.pixels, 100.0 * after.inside / after.pixels, before.pixels,
              100.0 * before.onSilhouette / before.pixels, 100.0 * before.inside / before.pixels, silhouette.pixels, residual.pixels,
              s.calibration.intersectionsUsed);
  // The outline is ~400 mm around: 2 px wide at 7.1 figure px per mm, some 5000 pixels.
  EXPECT_GT(after.pixels, 4000);
  EXPECT_GT(before.pixels, 2000);
  EXPECT_GE(after.onSilhouette, 0.95 * after.pixels);
  EXPECT_LE(before.onSilhouette, 0.5 * before.pixels);
  // Straddling the silhouette vs displaced: the after outline lies half inside, the before one
  // has its hanging belly and raised tail outside.
  EXPECT_NEAR(double(after.inside) / after.pixels, 0.5, 0.2);
  // The silhouette is drawn first, 4 px wide, and shows either side of the 2 px after outline.
  EXPECT_GT(silhouette.pixels, after.pixels / 2);
  EXPECT_GE(silhouette.onSilhouette, 0.95 * silhouette.pixels);
  // Every intersection used has its dot and vector.
  EXPECT_GE(residual.pixels, 9 * s.calibration.intersectionsUsed);
  // No mark of the colour the fit leaves out: every intersection was used.
  EXPECT_EQ(s.calibration.intersectionsUsed, s.calibration.intersectionsFound);
}

TEST(CorrectionFigure, TheSameInputsGiveTheSameBytes) {
  const Scene& s = scene();
  const auto a = photo::renderCorrectionFigure(s.image, s.calibration, s.silhouette.outlinePx, s.displacedMm, s.truthMm);
  const auto b = photo::renderCorrectionFigure(s.image, s.calibration, s.silhouette.outlinePx, s.displacedMm, s.truthMm);
  EXPECT_EQ(a.png, b.png);
  photo::CorrectionFigureOptions larger;
  larger.maxWidthPx = 4000;  // never enlarged
  const auto full = photo::renderCorrectionFigure(s.image, s.calibration, s.silhouette.outlinePx, s.displacedMm, s.truthMm, larger);
  EXPECT_EQ(full.width, s.image.width);
  EXPECT_EQ(full.photoHeight, s.image.height);
  EXPECT_NE(full.png, a.png);
}

TEST(CorrectionFigure, ThePhotoHasItsResidualsAtTheIntersections) {
  const Scene& s = scene();
  ASSERT_EQ(static_cast<int>(s.calibration.intersections.size()), s.calibration.intersectionsFound);
  double sum = 0.0;
  for (const auto& g : s.calibration.intersections) {
    // The whole grid is on the photo, so its numbering is the renderer's (origin at its corner).
    EXPECT_LT((s.rendered.gridToImage(g.gridMm) - g.imagePx).norm(), 0.5);
    EXPECT_LT((g.imagePx - g.residualPx - s.calibration.gridToImage(g.gridMm)).norm(), 1e-9);
    if (g.used) sum += g.residualPx.squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum / s.calibration.intersectionsUsed), s.calibration.rmsPx, 1e-12);
}

TEST(CorrectionFigure, AnEmptyPhotoIsAnInputError) {
  photo::Image none;
  none.source = "none.png";
  EXPECT_THROW(photo::renderCorrectionFigure(none, {}, {}, {}, {}), Error);
}
