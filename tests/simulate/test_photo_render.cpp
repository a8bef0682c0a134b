// The reference photo: the silhouette measured back through the recorded mapping matches the
// truth profile; the grid lies where the mapping says, all around the fish and faintly through
// its rim; the lens bends straight grid lines as recorded; the fish is textured (darker back,
// lighter belly, an eye, pale patches, highlights) and casts a slight shadow; 8/16 bit,
// grey/colour, PNG and JPEG files; determinism; truth.json's photo block; the body's widest
// point and dorsal outline; the top (dorsal) photo's edges; the parallax's magnification.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/simulate/truth_json.hpp"

using namespace bodymodel;

namespace {
const ParametricBody& body() {
  static const ParametricBody b;
  return b;
}

const LateralPhoto& photo() {
  static const LateralPhoto p = renderLateralPhoto(body());
  return p;
}

// Bilinear grey level (0..255) at an image position.
double sample(const LateralPhoto& p, const Eigen::Vector2d& q) {
  const int c = static_cast<int>(std::floor(q.x())), r = static_cast<int>(std::floor(q.y()));
  if (c < 0 || r < 0 || c + 1 >= p.width || r + 1 >= p.height) return 255.0;
  const double fx = q.x() - c, fy = q.y() - r;
  auto at = [&](int rr, int cc) { return 255.0 * p.grey(cc, rr); };
  return (1 - fy) * ((1 - fx) * at(r, c) + fx * at(r, c + 1)) + fy * ((1 - fx) * at(r + 1, c) + fx * at(r + 1, c + 1));
}

double atBody(double x, double z) { return sample(photo(), photo().bodyToImage({x, z})); }

// Mean grey level (0..255) over a body-frame box.
double meanOverBody(double x0, double x1, double z0, double z1) {
  double sum = 0.0;
  int n = 0;
  for (double x = x0; x <= x1; x += 0.25)
    for (double z = z0; z <= z1; z += 0.25) sum += atBody(x, z), ++n;
  return sum / n;
}
}  // namespace

TEST(PhotoRender, SilhouetteMeasuredThroughTheMappingMatchesTheTruthProfile) {
  double worst = 0.0;
  for (double x = 5.0; x <= 185.0; x += 5.0) {
    const double zd = body().dorsalZ(x), zv = body().ventralZ(x);
    double paperAbove = 0.0, paperBelow = 0.0;  // brightest nearby paper (skips grid lines)
    for (double d = 1.5; d <= 4.0; d += 0.05)
      paperAbove = std::max(paperAbove, atBody(x, zd + d)), paperBelow = std::max(paperBelow, atBody(x, zv - d));
    // Walk out from just inside the edge to the first crossing of the half-way level.
    auto edge = [&](double from, double to, double paper) {
      const double inside = atBody(x, from), level = 0.5 * (inside + paper), step = (to - from) / 4000.0;
      EXPECT_LT(inside, 0.75 * paper) << "no dark fish inside the edge at x = " << x;
      double previous = inside;
      for (int i = 1; i <= 4000; ++i) {
        const double z = from + i * step, value = atBody(x, z);
        if (value > level) return z - step * (value - level) / (value - previous);
        previous = value;
      }
      return to;
    };
    const double inset = std::min(0.3, 0.25 * (zd - zv));
    const double measuredD = edge(zd - inset, zd + 2.0, paperAbove);
    const double measuredV = edge(zv + inset, zv - 2.0, paperBelow);
    // Within 2 px; within 5 px on the thin tail, where the translucent rim is all there is.
    const double tolerance = zd - zv >= 3.0 ? 0.2 : 0.5;
    EXPECT_NEAR(measuredD, zd, tolerance) << "dorsal edge at x = " << x;
    EXPECT_NEAR(measuredV, zv, tolerance) << "ventral edge at x = " << x;
    worst = std::max({worst, std::abs(measuredD - zd), std::abs(measuredV - zv)});
  }
  RecordProperty("worst_edge_error_mm", std::to_string(worst));
  std::printf("photo silhouette: worst edge error %.3f mm\n", worst);
}

TEST(PhotoRender, GridLinesAreWhereTheRecordedMappingPutsThemAllAroundTheFish) {
  const PhotoRenderOptions o;
  EXPECT_LT((photo().bodyToPixel - photo().gridToPixel * photo().bodyToGrid).norm(), 1e-9);
  // Along rows of paper below and above the fish: lines at multiples of 10 mm are darker than between.
  for (double gz : {5.0, 55.0}) {
    int darker = 0, total = 0;
    for (double gx = 10.0; gx < o.gridWidthMm; gx += o.gridMm) {
      const double onLine = sample(photo(), photo().gridToImage({gx, gz}));
      const double between = sample(photo(), photo().gridToImage({gx + 5.0, gz}));
      darker += onLine < between - 40.0 ? 1 : 0;
      ++total;
    }
    EXPECT_EQ(darker, total) << "row z = " << gz;
  }
  // The mapping has a real (if mild) perspective and about 10 px/mm.
  const Eigen::Vector2d a = photo().gridToImage({100.0, 30.0}), b = photo().gridToImage({110.0, 30.0});
  EXPECT_NEAR((b - a).norm() / 10.0, o.pxPerMm, 0.5);
  EXPECT_GT(std::abs(photo().gridToPixel(2, 0)) + std::abs(photo().gridToPixel(2, 1)), 1e-7);
}

TEST(PhotoRender, TheLensBendsStraightLinesAsRecorded) {
  const RadialDistortion& lens = photo().lens;
  EXPECT_DOUBLE_EQ(lens.k1, PhotoRenderOptions{}.radialK1);
  EXPECT_NEAR(lens.centre.x(), 0.5 * (photo().width - 1), 1e-12);
  // A corner moves by k1 · r0 toward the centre (barrel); undistort inverts distort.
  const Eigen::Vector2d corner(0.0, 0.0);
  const Eigen::Vector2d ideal = lens.undistort(corner);
  EXPECT_LT((lens.distort(ideal) - corner).norm(), 1e-9);
  EXPECT_NEAR((ideal - corner).norm(), std::abs(lens.k1) * lens.radius, 0.1 * std::abs(lens.k1) * lens.radius);
  // The grid's bottom line is no straight line in the image: its middle sags off the chord.
  const Eigen::Vector2d left = photo().gridToImage({0.0, 0.0}), right = photo().gridToImage({220.0, 0.0});
  const Eigen::Vector2d middle = photo().gridToImage({110.0, 0.0});
  const Eigen::Vector2d chord = (right - left).normalized();
  const double sag = std::abs((middle - left).x() * chord.y() - (middle - left).y() * chord.x());
  EXPECT_GT(sag, 1.0);
  // The recorded outline is the body outline through the whole mapping.
  ASSERT_EQ(photo().outlinePx.size(), body().lateralOutline().size());
  EXPECT_LT((photo().outlinePx[700] - photo().bodyToImage(body().lateralOutline()[700])).norm(), 1e-9);
}

TEST(PhotoRender, TheFishIsShadedTexturedAndCastsASlightShadowAndItsRimShowsTheGrid) {
  // Darker back, lighter belly (trunk, between the pale patches' influence: the means of long strips).
  double back = 0.0, belly = 0.0;
  for (double x = 30.0; x <= 150.0; x += 1.0) {
    const double zd = body().dorsalZ(x), zv = body().ventralZ(x), h = zd - zv;
    back += atBody(x, zd - 0.2 * h), belly += atBody(x, zv + 0.2 * h);
  }
  EXPECT_LT(back, belly);
  // Texture: grey levels vary inside the fish far more than sensor noise would.
  std::vector<double> inside;
  for (double x = 20.0; x <= 160.0; x += 0.5) inside.push_back(atBody(x, 0.5 * (body().dorsalZ(x) + body().ventralZ(x))));
  double mean = 0.0, var = 0.0;
  for (double v : inside) mean += v;
  mean /= inside.size();
  for (double v : inside) var += (v - mean) * (v - mean);
  EXPECT_GT(std::sqrt(var / inside.size()), 8.0);
  // Somewhere on the fish: a pale patch (well above the dark fish) and a highlight (near white).
  double brightest = 0.0;
  for (double x = 5.0; x <= 150.0; x += 0.25)
    for (double w = 0.1; w <= 0.9; w += 0.02)
      brightest = std::max(brightest, atBody(x, body().ventralZ(x) + w * body().height(x)));
  EXPECT_GT(brightest, 180.0);
  // The shadow: paper just below the belly is darker than paper just above the back.
  const double below = meanOverBody(60.0, 100.0, body().ventralZ(80.0) - 2.6, body().ventralZ(80.0) - 1.6);
  const double above = meanOverBody(60.0, 100.0, body().dorsalZ(80.0) + 1.6, body().dorsalZ(80.0) + 2.6);
  EXPECT_LT(below, above - 3.0);
  // Through the rim: a grid line crossing the dorsal edge is darker there than the rim beside it.
  const PhotoRenderOptions o;
  LateralPhoto bare = renderLateralPhoto(body(), [] {
    PhotoRenderOptions q;
    q.gridLevel = q.paperLevel;  // no grid lines
    return q;
  }());
  int darkerOnLines = 0, lines = 0;
  const Eigen::Matrix3d gridToBody = photo().bodyToGrid.inverse();
  for (double gx = 40.0; gx <= 160.0; gx += o.gridMm) {
    // Where the vertical grid line gx meets the dorsal edge (by bisection on the body's x).
    double lo = 0.0, hi = 190.0;
    for (int i = 0; i < 60; ++i) {
      const double x = 0.5 * (lo + hi);
      const Eigen::Vector3d g = photo().bodyToGrid * Eigen::Vector3d(x, body().dorsalZ(x), 1.0);
      (g.x() < gx ? lo : hi) = x;
    }
    const Eigen::Vector3d g = photo().bodyToGrid * Eigen::Vector3d(lo, body().dorsalZ(lo), 1.0);
    const Eigen::Vector3d rim = gridToBody * Eigen::Vector3d(g.x(), g.y() - 0.15, 1.0);  // just inside the edge
    const Eigen::Vector2d at = photo().bodyToImage(rim.head<2>());
    darkerOnLines += sample(photo(), at) < sample(bare, at) - 2.0 ? 1 : 0;
    ++lines;
  }
  EXPECT_GE(darkerOnLines, lines - 1);
}

TEST(PhotoRender, IsDeterministicForASeedAndRoundTripsThroughPngAndJpeg) {
  const LateralPhoto again = renderLateralPhoto(body());
  EXPECT_EQ(again.samples, photo().samples);
  PhotoRenderOptions other;
  other.seed = 2;
  const LateralPhoto different = renderLateralPhoto(body(), other);
  EXPECT_NE(different.samples, photo().samples);
  EXPECT_GT((different.bodyToPixel - photo().bodyToPixel).norm(), 1e-3);

  const auto dir = std::filesystem::temp_directory_path();
  for (bool colour : {false, true}) {
    for (int depth : {8, 16}) {
      PhotoRenderOptions o;
      o.colour = colour;
      o.bitDepth = depth;
      o.gridWidthMm = 80.0;  // small: a quick round trip
      const LateralPhoto p = renderLateralPhoto(body(), o);
      const auto path = dir / "bodymodel_photo_render_test.png";
      writePng(p, path);
      const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
      std::filesystem::remove(path);
      ASSERT_EQ(back.type(), CV_MAKETYPE(depth == 16 ? CV_16U : CV_8U, colour ? 3 : 1));
      ASSERT_EQ(back.cols, p.width);
      ASSERT_EQ(back.rows, p.height);
      std::size_t mismatches = 0;
      for (int r = 0; r < p.height; ++r)
        for (int c = 0; c < p.width; ++c)
          for (int k = 0; k < p.channels; ++k) {
            const int kk = colour ? 2 - k : 0;  // OpenCV reads BGR
            const double v = depth == 16 ? back.ptr<std::uint16_t>(r)[c * p.channels + kk] : back.ptr<std::uint8_t>(r)[c * p.channels + kk];
            mismatches += v != p.samples[(static_cast<std::size_t>(r) * p.width + c) * p.channels + k];
          }
      EXPECT_EQ(mismatches, 0u) << "colour " << colour << " depth " << depth;
    }
  }
  const auto jpeg = dir / "bodymodel_photo_render_test.jpg";
  writeJpeg(photo(), jpeg, 80);
  const cv::Mat decoded = cv::imread(jpeg.string(), cv::IMREAD_UNCHANGED);
  const auto bytes = std::filesystem::file_size(jpeg);
  std::filesystem::remove(jpeg);
  ASSERT_EQ(decoded.type(), CV_8UC1);
  double worst = 0.0;
  for (int r = 0; r < photo().height; r += 7)
    for (int c = 0; c < photo().width; c += 7) worst = std::max(worst, std::abs(decoded.at<std::uint8_t>(r, c) - 255.0 * photo().grey(c, r)));
  EXPECT_LT(worst, 30.0);  // lossy, but the same picture
  EXPECT_LT(bytes, static_cast<std::uintmax_t>(photo().width) * photo().height / 4);
}

TEST(PhotoRender, TruthJsonRecordsTheMappingLensAndOutline) {
  const SimulatedCast cast = simulateCast();
  PhotoTruth t;
  t.width = photo().width;
  t.height = photo().height;
  t.bodyToGrid = photo().bodyToGrid;
  t.gridToPixel = photo().gridToPixel;
  t.bodyToPixel = photo().bodyToPixel;
  t.lens = photo().lens;
  for (const auto& p : body().lateralOutline(200)) t.outlinePx.push_back(photo().bodyToImage(p));
  const auto j = nlohmann::json::parse(simulationTruthJson(cast, TruthFiles{}, t))["photo"];
  EXPECT_EQ(j["lens_distortion"]["k1"].get<double>(), photo().lens.k1);
  EXPECT_EQ(j["lens_distortion"]["radius_px"].get<double>(), photo().lens.radius);
  ASSERT_EQ(j["outline_px"].size(), t.outlinePx.size());
  for (std::size_t i = 0; i < t.outlinePx.size(); i += 37) {
    EXPECT_NEAR(j["outline_px"][i][0].get<double>(), t.outlinePx[i].x(), 5e-4);
    EXPECT_NEAR(j["outline_px"][i][1].get<double>(), t.outlinePx[i].y(), 5e-4);
  }
  EXPECT_EQ(j["bit_depth"], 8);
  EXPECT_EQ(j["channels"], 1);
}

TEST(PhotoRender, RejectsBadOptionsAndUnwritablePaths) {
  PhotoRenderOptions o;
  o.bitDepth = 12;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
  o = {};
  o.radialK1 = 0.5;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
  o = {};
  o.edgeOpacity = 0.0;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
  EXPECT_THROW(writePng(photo(), "/nonexistent-dir/x.png"), Error);
  EXPECT_THROW(writeJpeg(photo(), "/nonexistent-dir/x.jpg"), Error);
  EXPECT_THROW(writeJpeg(photo(), "/tmp/x.jpg", 0), Error);
}

TEST(PhotoRender, TheBodysWidestPointAndDorsalOutline) {
  const ParametricBody::Widest at25 = body().widestPoint(25.0);
  EXPECT_NEAR(at25.halfWidth, 5.95, 0.01);  // docs/simulate.md: maximum half-width 5.95 mm at x ≈ 25 mm
  for (double x : {10.0, 57.0, 120.0}) {
    const ParametricBody::Widest w = body().widestPoint(x);
    for (double theta = 0.05; theta < 3.1; theta += 0.05) EXPECT_LE(body().pointAtX(x, theta).y(), w.halfWidth + 1e-9) << x;
    EXPECT_GT(w.z, body().ventralZ(x));
    EXPECT_LT(w.z, body().dorsalZ(x));
  }
  EXPECT_EQ(body().widestPoint(0.0).halfWidth, 0.0);
  EXPECT_EQ(body().widestPoint(body().length()).halfWidth, 0.0);
  const auto outline = body().dorsalOutline(100);
  ASSERT_EQ(outline.size(), 198u);
  EXPECT_NEAR(outline[0].norm(), 0.0, 1e-12);
  EXPECT_NEAR(outline[99].x(), body().length(), 1e-9);
  for (std::size_t i = 1; i < 99; ++i) EXPECT_NEAR(outline[i].y(), -outline[197 - i + 1].y(), 1e-12);
}

TEST(PhotoRender, TheDorsalPhotoShowsTheWidthProfile) {
  PhotoRenderOptions o;
  o.seed = 3;
  const LateralPhoto top = renderDorsalPhoto(body(), o);
  EXPECT_EQ(top.view, PhotoView::Dorsal);
  EXPECT_EQ(top.width, photo().width);
  EXPECT_EQ(top.outlinePx.size(), body().dorsalOutline().size());
  const auto atTop = [&](double x, double y) { return sample(top, top.bodyToImage({x, y})); };
  // Across the body at each station: dark inside |y| < half-width, paper outside, the edge
  // (half-way level) within 0.2 mm of the half-width where the fish is at least 3 mm wide,
  // within 0.5 mm where it is thinner (as the lateral photo's edges).
  double worst = 0.0, worstThin = 0.0;
  for (double x = 10.0; x <= 170.0; x += 10.0) {
    const double w = body().widestPoint(x).halfWidth;
    double paper = 0.0;
    for (double d = 1.5; d <= 4.0; d += 0.05) paper = std::max(paper, atTop(x, w + d));
    // The fish just inside the edge (its pattern changes across the back: a highlight may lie
    // mid-way), then a walk out from there to the first crossing of the half-way level.
    std::vector<double> near;
    for (double d = 0.2; d <= 0.4001; d += 0.05) near.push_back(atTop(x, w - d));
    std::sort(near.begin(), near.end());
    const double inside = near[near.size() / 2];
    double y = w - 0.6;
    while (atTop(x, y) < 0.5 * (inside + paper) && y < w + 3.0) y += 0.01;
    EXPECT_LT(atTop(x, 0.0), paper - 60.0) << x;
    (2.0 * w >= 3.0 ? worst : worstThin) = std::max(2.0 * w >= 3.0 ? worst : worstThin, std::abs(y - w));
  }
  std::printf("dorsal photo: edge within %.3f mm of the half-width where at least 3 mm wide, %.3f mm where thinner (x = 10..170 mm)\n",
              worst, worstThin);
  EXPECT_LT(worst, 0.2);
  EXPECT_LT(worstThin, 0.5);
  // Shaded as the back: darker along the midline than toward the flanks.
  EXPECT_LT(atTop(60.0, 0.0), atTop(60.0, 0.7 * body().widestPoint(60.0).halfWidth));
}

TEST(PhotoRender, ParallaxMagnifiesTheOutlineAboutTheNadir) {
  PhotoRenderOptions o;
  o.cameraHeightMm = 300.0;
  o.liftMm = 2.0;
  const LateralPhoto seen = renderLateralPhoto(body(), o);
  EXPECT_EQ(seen.cameraHeightMm, 300.0);
  const Eigen::Vector2d nadir = seen.nadirGridMm;
  EXPECT_LT((seen.gridToImage(nadir) - seen.lens.centre).norm(), 1e-6);  // under the image centre
  // Each outline point is seen farther from the nadir by d/(D − d) of its distance, in the
  // same direction; the grid is where it was (same placement and camera as without parallax).
  const Eigen::Matrix3d pixelToGrid = seen.gridToPixel.inverse();
  const auto outline = body().lateralOutline();
  const double largestHalfWidth = largestHalfWidthMm(body());
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < outline.size(); i += 10) {
    const Eigen::Vector2d g = applyHomography(seen.bodyToGrid, outline[i]);
    const Eigen::Vector2d s = applyHomography(pixelToGrid, seen.lens.undistort(seen.outlinePx[i]));
    const double d = largestHalfWidth + 2.0;  // the fish lies level, on its widest part
    const Eigen::Vector2d expected = (g - nadir) * (d / (300.0 - d));
    worst = std::max(worst, (s - g - expected).norm());
    largest = std::max(largest, (s - g).norm());
  }
  std::printf("parallax (camera 300 mm, lift 2 mm): outline moved by up to %.3f mm, off the model by %.2g mm\n", largest, worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(largest, 1.5);
  EXPECT_LT((seen.gridToPixel - photo().gridToPixel).norm(), 1e-12);
  // The paper far from the fish is the same picture; the fish is not.
  EXPECT_EQ(seen.grey(40, 40), photo().grey(40, 40));
  EXPECT_NE(seen.samples, photo().samples);
  // truth.json says so.
  PhotoTruth t;
  t.cameraHeightMm = seen.cameraHeightMm;
  t.liftMm = seen.liftMm;
  t.nadirGridMm = nadir;
  const auto j = nlohmann::json::parse(simulationTruthJson(simulateCast(), TruthFiles{}, t))["photo"];
  EXPECT_EQ(j["parallax"]["camera_height_mm"].get<double>(), 300.0);
  EXPECT_EQ(j["parallax"]["lift_mm"].get<double>(), 2.0);
  EXPECT_NEAR(j["parallax"]["nadir_grid_mm"][0].get<double>(), nadir.x(), 1e-12);
  t.cameraHeightMm = 0.0;
  EXPECT_FALSE(nlohmann::json::parse(simulationTruthJson(simulateCast(), TruthFiles{}, t))["photo"].contains("parallax"));
  // A camera too close, a negative height or lift: input errors.
  o.cameraHeightMm = 10.0;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
  o.cameraHeightMm = -1.0;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
  o.cameraHeightMm = 300.0;
  o.liftMm = -1.0;
  EXPECT_THROW(renderLateralPhoto(body(), o), Error);
}
