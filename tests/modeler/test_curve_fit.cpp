// Fairing against analytic curves: the faired curve must lie closer to the true curve
// than the noisy points do, and residuals must be the points' real distances.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bodymodel/curve_fit.hpp"

using namespace bodymodel;

namespace {
// An ellipse-like closed curve with a dent, so that the fit is not trivially exact.
Point3 closedTruth(double t) {
  const double a = 2 * M_PI * t;
  const double r = 1.0 + 0.15 * std::cos(3 * a);
  return {1.5 * std::sin(2 * a), 6.0 * r * std::sin(a), 12.0 * r * std::cos(a)};
}
Point3 openTruth(double t) { return {190.0 * t, 3.0 * std::sin(5 * t), 14.0 * std::sqrt(t) * (1.0 - t)}; }

// Distance from p to the truth curve by dense sampling plus local refinement.
template <class F>
double distanceToTruth(const Point3& p, F truth, bool closed) {
  double best = 1e300, bestT = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i / 4000.0;
    const double d = (truth(t) - p).norm();
    if (d < best) best = d, bestT = t;
  }
  for (double h = 1.0 / 4000; h > 1e-9; h *= 0.5)
    for (double t : {bestT - h, bestT + h}) {
      if (!closed && (t < 0 || t > 1)) continue;
      const double d = (truth(t) - p).norm();
      if (d < best) best = d, bestT = t;
    }
  return best;
}
}  // namespace

TEST(CurveFit, ClosedCurveIsPeriodicAndFollowsTruthBetterThanNoise) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.2 / std::sqrt(3.0));
  std::vector<Point3> pts;
  for (int i = 0; i < 40; ++i) pts.push_back(closedTruth((i + 0.3) / 40.0) + Point3(noise(rng), noise(rng), noise(rng)));
  const CurveFit fit = fitClosedCurve(pts);
  ASSERT_TRUE(fit.curve->IsPeriodic());
  EXPECT_NEAR(fit.curve->FirstParameter(), 0.0, 1e-12);
  EXPECT_NEAR(fit.curve->LastParameter(), 1.0, 1e-12);
  // residuals are the perpendicular part of the noise: RMS about 0.2*sqrt(2/3)
  EXPECT_LT(fit.rms, 0.2);
  EXPECT_GT(fit.rms, 0.08);
  double sq = 0, worst = 0;
  for (int i = 0; i < 200; ++i) {
    const gp_Pnt q = fit.curve->Value(i / 200.0);
    const double d = distanceToTruth(Point3(q.X(), q.Y(), q.Z()), closedTruth, true);
    sq += d * d;
    worst = std::max(worst, d);
  }
  // the points' own perpendicular error is 0.2*sqrt(2/3) = 0.163 mm RMS
  EXPECT_LT(std::sqrt(sq / 200), 0.125);
  EXPECT_LT(worst, 0.3);
  // residuals really are distances to the curve
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const gp_Pnt q = fit.curve->Value(fit.parameters[i]);
    EXPECT_NEAR((Point3(q.X(), q.Y(), q.Z()) - pts[i]).norm(), fit.distances[i], 1e-12);
  }
}

TEST(CurveFit, OpenCurveSpansItsPointsAndFaresNoise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2 / std::sqrt(3.0));
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Point3> pts;
  const int m = 80;
  for (int i = 0; i < m; ++i) {
    const double t = std::clamp((i + (i > 0 && i < m - 1 ? jitter(rng) : 0.0)) / (m - 1), 0.0, 1.0);
    pts.push_back(openTruth(t) + Point3(noise(rng), noise(rng), noise(rng)));
  }
  const CurveFit fit = fitOpenCurve(pts);
  ASSERT_FALSE(fit.curve->IsPeriodic());
  EXPECT_LT(fit.rms, 0.2);
  double sq = 0;
  for (int i = 0; i <= 300; ++i) {
    const gp_Pnt q = fit.curve->Value(i / 300.0);
    const double d = distanceToTruth(Point3(q.X(), q.Y(), q.Z()), openTruth, false);
    sq += d * d;
  }
  EXPECT_LT(std::sqrt(sq / 301), 0.125);  // points: 0.163 mm RMS
  EXPECT_NEAR(fit.parameters.front(), 0.0, 0.02);
  EXPECT_NEAR(fit.parameters.back(), 1.0, 0.02);
}

TEST(CurveFit, ExactDataOnASmoothCurveIsReproducedClosely) {
  std::vector<Point3> pts;
  for (int i = 0; i < 60; ++i) pts.push_back(closedTruth(i / 60.0));
  const CurveFit fit = fitClosedCurve(pts);
  EXPECT_LT(fit.max, 0.02);
}

TEST(CurveFit, TooFewOrCoincidentPointsAreGeometryErrors) {
  std::vector<Point3> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(fitClosedCurve(three), Error);
  std::vector<Point3> same(6, Point3(1, 2, 3));
  EXPECT_THROW(fitOpenCurve(same), Error);
}
