// The reference photo: the silhouette measured back through the recorded body → pixel mapping
// matches the truth height profile; the grid lies where the mapping says; determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/photo_render.hpp"

using namespace bodymodel;

namespace {
const ParametricBody& body() {
  static const ParametricBody b;
  return b;
}

const LateralPhoto& photo() {
  static const LateralPhoto p = renderLateralPhoto(body().lateralOutline());
  return p;
}

// Bilinear grey level at a pixel position.
double sample(const LateralPhoto& p, const Eigen::Vector2d& q) {
  const int c = static_cast<int>(std::floor(q.x())), r = static_cast<int>(std::floor(q.y()));
  if (c < 0 || r < 0 || c + 1 >= p.width || r + 1 >= p.height) return 255.0;
  const double fx = q.x() - c, fy = q.y() - r;
  auto at = [&](int rr, int cc) { return static_cast<double>(p.gray[static_cast<std::size_t>(rr) * p.width + cc]); };
  return (1 - fy) * ((1 - fx) * at(r, c) + fx * at(r, c + 1)) + fy * ((1 - fx) * at(r + 1, c) + fx * at(r + 1, c + 1));
}

double atBody(double x, double z) { return sample(photo(), applyHomography(photo().bodyToPixel, {x, z})); }
}  // namespace

TEST(PhotoRender, SilhouetteMeasuredThroughTheMappingMatchesTheTruthProfile) {
  double worst = 0.0;
  for (double x = 5.0; x <= 185.0; x += 5.0) {
    const double zd = body().dorsalZ(x), zv = body().ventralZ(x);
    const double inside = atBody(x, 0.5 * (zd + zv));
    double paperAbove = 0.0, paperBelow = 0.0;  // brightest nearby paper (skips grid lines)
    for (double d = 1.5; d <= 4.0; d += 0.05)
      paperAbove = std::max(paperAbove, atBody(x, zd + d)), paperBelow = std::max(paperBelow, atBody(x, zv - d));
    ASSERT_LT(inside, 0.5 * paperAbove) << "no dark fish at x = " << x;
    // Walk out from the middle of the fish to the first crossing of the half-way level (the
    // silhouette is the dark region around the body; grid lines touch it only from outside).
    auto edge = [&](double from, double to, double paper) {
      const double level = 0.5 * (inside + paper), step = (to - from) / 4000.0;
      double previous = atBody(x, from);
      for (int i = 1; i <= 4000; ++i) {
        const double z = from + i * step, value = atBody(x, z);
        if (value > level) return z - step * (value - level) / (value - previous);
        previous = value;
      }
      return to;
    };
    const double middle = 0.5 * (zd + zv);
    const double measuredD = edge(middle, zd + 2.0, paperAbove);
    const double measuredV = edge(middle, zv - 2.0, paperBelow);
    EXPECT_NEAR(measuredD, zd, 0.5) << "dorsal edge at x = " << x;
    EXPECT_NEAR(measuredV, zv, 0.5) << "ventral edge at x = " << x;
    worst = std::max({worst, std::abs(measuredD - zd), std::abs(measuredV - zv)});
  }
  RecordProperty("worst_edge_error_mm", std::to_string(worst));
  std::printf("photo silhouette: worst edge error %.3f mm\n", worst);
}

TEST(PhotoRender, GridLinesAreWhereTheRecordedMappingPutsThem) {
  const PhotoRenderOptions o;
  const Eigen::Matrix3d gridToPixel = photo().gridToPixel;
  EXPECT_LT((photo().bodyToPixel - gridToPixel * photo().bodyToGrid).norm(), 1e-9);
  // Along a row of paper below the fish: lines at multiples of 10 mm are darker than between.
  int darker = 0, total = 0;
  for (double gx = 10.0; gx < o.gridWidthMm; gx += o.gridMm) {
    const double onLine = sample(photo(), applyHomography(gridToPixel, {gx, 5.0}));
    const double between = sample(photo(), applyHomography(gridToPixel, {gx + 5.0, 5.0}));
    darker += onLine < between - 40.0 ? 1 : 0;
    ++total;
  }
  EXPECT_EQ(darker, total);
  // The mapping has a real (if mild) perspective and about 10 px/mm.
  const Eigen::Vector2d a = applyHomography(gridToPixel, {100.0, 30.0}), b = applyHomography(gridToPixel, {110.0, 30.0});
  EXPECT_NEAR((b - a).norm() / 10.0, o.pxPerMm, 0.5);
  EXPECT_GT(std::abs(gridToPixel(2, 0)) + std::abs(gridToPixel(2, 1)), 1e-7);
}

TEST(PhotoRender, IsDeterministicForASeedAndRoundTripsThroughPng) {
  const LateralPhoto again = renderLateralPhoto(body().lateralOutline());
  EXPECT_EQ(again.gray, photo().gray);
  PhotoRenderOptions other;
  other.seed = 2;
  const LateralPhoto different = renderLateralPhoto(body().lateralOutline(), other);
  EXPECT_NE(different.gray, photo().gray);
  EXPECT_GT((different.bodyToPixel - photo().bodyToPixel).norm(), 1e-3);

  const auto path = std::filesystem::temp_directory_path() / "bodymodel_photo_render_test.png";
  writePng(photo(), path);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  std::filesystem::remove(path);
  ASSERT_EQ(back.type(), CV_8UC1);
  ASSERT_EQ(back.cols, photo().width);
  ASSERT_EQ(back.rows, photo().height);
  EXPECT_TRUE(std::equal(photo().gray.begin(), photo().gray.end(), back.datastart));
}

TEST(PhotoRender, RejectsADegenerateOutline) {
  EXPECT_THROW(renderLateralPhoto({{0, 0}, {1, 1}}), Error);
  EXPECT_THROW(writePng(photo(), "/nonexistent-dir/x.png"), Error);
}
