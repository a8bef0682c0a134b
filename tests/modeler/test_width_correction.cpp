// The top photo's correction geometry: the map moves the midline, scales the width and turns a
// leaning section back; the model's dorsal projection is the truth's top view; a simulated
// cast bent sideways and widened, corrected against the truth's top outline, is the truth's
// top view again, and an undistorted one is not moved.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/width_correction.hpp"

using namespace bodymodel;

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

WidthCorrection uniformCorrection(double lean, double offsetSlope, double offset, double scale) {
  WidthCorrection c;
  c.stepMm = 1.0;
  for (int i = 0; i <= 40; ++i) {
    WidthStation s;
    s.xMm = i;
    s.midlineMm = std::tan(lean) * i;
    s.midlineOffsetMm = offset + offsetSlope * i;
    s.widthScale = scale;
    s.leanDeg = lean * kDeg;
    s.tiltDeg = (std::atan(std::tan(lean) + offsetSlope) - lean) * kDeg;
    c.profile.push_back(s);
  }
  c.maxMoveMm = 1.0;
  return c;
}

// The distance from a point (x, y) to the closed polygon.
double distanceToPolygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& polygon) {
  double best = 1e300;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d ab = polygon[(i + 1) % polygon.size()] - a;
    const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * ab - q).squaredNorm());
  }
  return std::sqrt(best);
}

// The truth's top outline in the cast's body frame (the frame the curves were found in).
std::vector<Eigen::Vector2d> truthTopOutline(const SimulatedCast& cast, const CurveSet& curves) {
  const ParametricBody body(cast.body);
  const Eigen::Isometry3d map = curves.digitizerToBody * cast.bodyToDigitizer;
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : body.dorsalOutline(600)) {
    const Point3 q = map * Point3(p.x(), p.y(), body.widestPoint(p.x()).z);
    out.emplace_back(q.x(), q.y());
  }
  return out;
}

// The largest distance of the model's dorsal projection from the truth's top outline (the last
// 3 mm of the tail, its filament, left out).
double worstDistance(const std::vector<Eigen::Vector2d>& model, const std::vector<Eigen::Vector2d>& truth, double length) {
  double worst = 0.0;
  for (const auto& p : model)
    if (p.x() > 1.0 && p.x() < length - 3.0) worst = std::max(worst, distanceToPolygon(p, truth));
  return worst;
}

}  // namespace

TEST(WidthCorrectionGeometry, TheMapMovesTheMidlineAndScalesTheWidth) {
  const WidthCorrection c = uniformCorrection(0.0, 0.0, 2.0, 1.2);
  const Point3 p = c.apply({5.0, 1.0, 3.0});
  EXPECT_NEAR(p.x(), 5.0, 1e-12);
  EXPECT_NEAR(p.y(), 2.0 + 1.2, 1e-12);
  EXPECT_EQ(p.z(), 3.0);
  EXPECT_NEAR(c.apply({5.0, -2.0, 0.0}).y(), 2.0 - 2.4, 1e-12);
  WidthCorrection none = c;
  none.maxMoveMm = 0.0;  // nothing applied: the identity
  EXPECT_EQ(none.apply({5.0, 1.0, 3.0}), Point3(5.0, 1.0, 3.0));
}

// A cast whose midline leans by 10° (y = tan 10° · x) with its sections leaning with it;
// corrected to a straight midline, a point of the section at station 20 goes to the plane x = 20.
TEST(WidthCorrectionGeometry, ALeaningSectionIsTurnedBackAboutItsMidlinePoint) {
  const double lean = 10.0 / kDeg;
  const WidthCorrection c = uniformCorrection(lean, -std::tan(lean), 0.0, 1.0);
  for (double eta : {-4.0, -1.0, 2.5, 6.0}) {
    const Point3 onSection(20.0 - eta * std::sin(lean), std::tan(lean) * 20.0 + eta * std::cos(lean), 1.5);
    const Point3 p = c.apply(onSection);
    EXPECT_NEAR(p.x(), 20.0, 1e-6) << eta;
    EXPECT_NEAR(p.y(), eta, 1e-6) << eta;
    EXPECT_EQ(p.z(), 1.5);
  }
}

TEST(WidthCorrectionGeometry, TheDorsalProjectionIsTheTruthsTopView) {
  SimulateOptions o;
  o.seed = 3;
  const SimulatedCast cast = simulateCast(o);
  const CurveSet curves = buildCurveSet(cast.session);
  const std::vector<Eigen::Vector2d> model = dorsalProjection(curves);
  const double worst = worstDistance(model, truthTopOutline(cast, curves), curves.bodyLengthMm);
  std::printf("dorsal projection to the truth's top outline: largest %.3f mm\n", worst);
  EXPECT_LT(worst, 0.3);
}

// Against the truth's own top outline (a perfect photo): an undistorted cast is not moved; a cast
// bent 7 mm to the left and 15 % wider over the trunk is brought back onto the truth's top view.
TEST(WidthCorrectionGeometry, ABentWidenedCastIsCorrectedOntoTheTruthsTopView) {
  SimulateOptions o;
  o.seed = 4;
  {
    const SimulatedCast cast = simulateCast(o);
    const CurveSet curves = buildCurveSet(cast.session);
    const WidthCorrection c = computeWidthCorrection(curves, truthTopOutline(cast, curves));
    EXPECT_LT(c.maxMoveMm, 0.05);
  }
  o.lateralBendMm = -7.0;
  o.widthChange = 0.15;
  const SimulatedCast cast = simulateCast(o);
  CurveSet curves = buildCurveSet(cast.session);
  const std::vector<Eigen::Vector2d> truth = truthTopOutline(cast, curves);
  const double before = worstDistance(dorsalProjection(curves), truth, curves.bodyLengthMm);
  const WidthCorrection c = computeWidthCorrection(curves, truth);
  const CurveSet uncorrected = curves;
  applyWidthCorrection(curves, c);
  const double after = worstDistance(dorsalProjection(curves), truth, curves.bodyLengthMm);
  std::printf("top view to the truth's: largest %.3f mm before, %.3f mm after; sections turned up to %.2f deg\n", before, after,
              c.maxTiltDeg);
  EXPECT_GT(before, 3.0);
  EXPECT_LT(after, 0.3);
  EXPECT_GT(c.maxTiltDeg, 2.0);
  // Every point keeps its source and its z.
  for (std::size_t k = 0; k < curves.sections.size(); ++k)
    for (std::size_t i = 0; i < curves.sections[k].points.size(); ++i) {
      const DigitizedPoint &p = curves.sections[k].points[i], &q = uncorrected.sections[k].points[i];
      EXPECT_EQ(p.source.str(), q.source.str());
      EXPECT_EQ(p.position.z(), q.position.z());
    }
}
