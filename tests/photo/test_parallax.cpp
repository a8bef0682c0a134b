// The parallax correction: exact on known points, the inverse of applyParallax, and on a
// photo rendered with the camera 300 mm above the grid it brings the silhouette back onto the
// fish's true outline (the rails' plane) from about a millimetre off; bad parameters are input
// errors naming the photo.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <Eigen/LU>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/parallax.hpp"
#include "bodymodel/photo/silhouette.hpp"
#include "photo_test_support.hpp"

using namespace bodymodel;
using namespace bodymodel::phototest;

namespace {
photo::WidthProfile constantProfile(double halfWidth) {
  photo::WidthProfile w;
  w.snoutMm = {0.0, 0.0};
  w.tailMm = {1.0, 0.0};
  w.alongMm = {-1000.0, 1000.0};
  w.halfWidthMm = {halfWidth, halfWidth};
  return w;
}

// The height of the truth body's outline (its mid-plane) along its axis as it lies on the
// rendered photo's grid: level, its largest half-width everywhere (the fish rests on its
// widest part).
photo::WidthProfile truthProfile(const LateralPhoto& p) {
  photo::WidthProfile w;
  w.snoutMm = applyHomography(p.bodyToGrid, {0.0, 0.0});
  w.tailMm = applyHomography(p.bodyToGrid, {truthBody().length(), 0.0});
  const double resting = largestHalfWidthMm(truthBody());
  w.alongMm = {0.0, truthBody().length()};
  w.halfWidthMm = {resting, resting};
  return w;
}

struct Deviation {
  double mean = 0.0, p95 = 0.0, worst = 0.0;
};
// Distances of `points` to the polygon, leaving out the last 3 mm of the tail filament (under
// a line width high; the silhouette opens it away).
Deviation deviation(const std::vector<Eigen::Vector2d>& points, const std::vector<Eigen::Vector2d>& polygon, const LateralPhoto& p) {
  const Eigen::Matrix3d gridToBody = p.bodyToGrid.inverse();
  std::vector<double> d;
  for (const auto& q : points)
    if (applyHomography(gridToBody, q).x() < truthBody().length() - 3.0) d.push_back(distanceToPolygon(q, polygon));
  std::sort(d.begin(), d.end());
  Deviation out;
  for (double v : d) out.mean += v / d.size();
  out.p95 = d[static_cast<std::size_t>(0.95 * (d.size() - 1))];
  out.worst = d.back();
  return out;
}

// The outline's height (largest minus smallest z where it crosses x) at body station x.
double heightAt(const std::vector<Eigen::Vector2d>& outlineMm, const LateralPhoto& p, double x) {
  const Eigen::Matrix3d gridToBody = p.bodyToGrid.inverse();
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < outlineMm.size(); ++i) {
    const Eigen::Vector2d a = applyHomography(gridToBody, outlineMm[i]);
    const Eigen::Vector2d b = applyHomography(gridToBody, outlineMm[(i + 1) % outlineMm.size()]);
    if ((a.x() - x) * (b.x() - x) > 0.0 || a.x() == b.x()) continue;
    const double z = a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    lo = std::min(lo, z), hi = std::max(hi, z);
  }
  return hi - lo;
}
}  // namespace

TEST(Parallax, KnownPointsAndTheInverse) {
  photo::GridCalibration c;
  c.source = "p.png";
  photo::ParallaxOptions o;
  o.cameraHeightMm = 300.0;
  o.nadirMm = Eigen::Vector2d(0.0, 0.0);
  // d = 6 mm: a point seen 100 mm from the nadir lies at 100·294/300 = 98 mm.
  const auto corrected = photo::correctParallax({{100.0, 0.0}, {0.0, -50.0}, {0.0, 0.0}}, c, constantProfile(6.0), o);
  EXPECT_NEAR(corrected[0].x(), 98.0, 1e-12);
  EXPECT_NEAR(corrected[1].y(), -49.0, 1e-12);
  EXPECT_NEAR(corrected[2].norm(), 0.0, 1e-12);  // the nadir does not move
  o.liftMm = 3.0;                                 // d = 9 mm
  EXPECT_NEAR(photo::correctParallax({{100.0, 0.0}}, c, constantProfile(6.0), o)[0].x(), 97.0, 1e-12);

  // A width that changes along the body: applyParallax undoes correctParallax.
  photo::WidthProfile w;
  w.snoutMm = {20.0, 30.0};
  w.tailMm = {210.0, 34.0};
  w.alongMm = {0.0, 25.0, 100.0, 190.0};
  w.halfWidthMm = {0.0, 6.0, 4.5, 0.3};
  o.nadirMm = Eigen::Vector2d(110.0, 30.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 40; ++i) points.emplace_back(20.0 + 4.75 * i, 30.0 + 10.0 * std::sin(0.3 * i));
  const auto back = photo::applyParallax(photo::correctParallax(points, c, w, o), c, w, o);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((back[i] - points[i]).norm(), 1e-6) << i;
}

TEST(Parallax, BringsARenderedSilhouetteBackOntoTheRails) {
  struct Camera {
    double heightMm, liftMm;
  };
  // 300 mm: a 50 mm lens on a full-frame camera framing the 226 mm grid; 500 mm over a fish
  // floating 3 mm above the grid.
  for (const Camera camera : {Camera{300.0, 0.0}, Camera{500.0, 3.0}}) {
    PhotoRenderOptions render;
    render.cameraHeightMm = camera.heightMm;
    render.liftMm = camera.liftMm;
    const LateralPhoto seen = renderLateralPhoto(truthBody(), render);
    const photo::Image image = asImage(seen, "parallax.png");
    const photo::GridCalibration c = photo::calibrateGrid(image);
    const photo::Silhouette s = photo::findSilhouette(image, c);
    std::vector<Eigen::Vector2d> truthMm;  // the rails' true outline on the grid
    for (const auto& p : truthBody().lateralOutline()) truthMm.push_back(applyHomography(seen.bodyToGrid, p));
    photo::ParallaxOptions o;
    o.cameraHeightMm = camera.heightMm;
    o.liftMm = camera.liftMm;
    const auto corrected = photo::correctParallax(s.outlineMm, c, truthProfile(seen), o);
    const Deviation before = deviation(s.outlineMm, truthMm, seen), after = deviation(corrected, truthMm, seen);
    const double trueHeight = truthBody().height(57.0);
    const double heightBefore = heightAt(s.outlineMm, seen, 57.0) - trueHeight, heightAfter = heightAt(corrected, seen, 57.0) - trueHeight;
    std::printf("camera %.0f mm, lift %.0f mm: silhouette to the rails' outline, mean %.3f mm, 95 %% %.3f mm, worst %.3f mm, height at "
                "x = 57 mm %+.3f mm; corrected mean %.3f mm, 95 %% %.3f mm, worst %.3f mm, height %+.3f mm (nadir at %.2f, %.2f mm, "
                "found %.2f, %.2f)\n",
                camera.heightMm, camera.liftMm, before.mean, before.p95, before.worst, heightBefore, after.mean, after.p95, after.worst,
                heightAfter, seen.nadirGridMm.x(), seen.nadirGridMm.y(), c.imageToGrid(c.centre).x(), c.imageToGrid(c.centre).y());
    // Uncorrected: the outline is magnified, up to ~0.7 mm off across it, the body 0.5 mm too high.
    EXPECT_GT(before.p95, 0.5);
    EXPECT_GT(before.worst, 0.6);
    EXPECT_GT(heightBefore, 0.4);
    // Corrected: back within the silhouette's own error (0.01 mm mean on photos without parallax).
    EXPECT_LE(after.mean, 0.03);
    EXPECT_LE(after.p95, 0.1);
    EXPECT_LT(std::abs(heightAfter), 0.05);
    EXPECT_LT((c.imageToGrid(c.centre) - seen.nadirGridMm).norm(), 0.05);
  }
}

TEST(Parallax, BadParametersAreInputErrorsNamingThePhoto) {
  photo::GridCalibration c;
  c.source = "side.png";
  const auto expectError = [&](const photo::WidthProfile& w, const photo::ParallaxOptions& o, const std::string& words) {
    try {
      photo::correctParallax({{1.0, 1.0}}, c, w, o);
      FAIL() << "no error: " << words;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_NE(std::string(e.what()).find("side.png"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  photo::ParallaxOptions o;
  expectError(constantProfile(5.0), o, "camera height must be positive");
  o.cameraHeightMm = 8.0;
  expectError(constantProfile(5.0), o, "not above twice the outline's height");
  o.cameraHeightMm = 300.0;
  photo::WidthProfile w = constantProfile(5.0);
  w.halfWidthMm.pop_back();
  expectError(w, o, "at least two stations");
  w = constantProfile(5.0);
  w.alongMm = {3.0, 3.0};
  expectError(w, o, "must increase");
  w = constantProfile(-1.0);
  expectError(w, o, "negative width");
}
