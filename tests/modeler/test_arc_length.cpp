// Arc-length tables against curves whose lengths are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/arc_length.hpp"

namespace bodymodel {
namespace {

std::vector<double> uniform(double t0, double t1, int intervals) {
  std::vector<double> t;
  for (int i = 0; i <= intervals; ++i) t.push_back(t0 + (t1 - t0) * i / intervals);
  return t;
}

TEST(ArcLength, CumulativeLengthsOfAUnitSquare) {
  const std::vector<Point3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(cumulativeLengths(square), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(cumulativeLengths(square, true), (std::vector<double>{0, 1, 2, 3, 4})) << "closed: the chord back counts";
  EXPECT_EQ(cumulativeLengths({{5, 5, 5}}), (std::vector<double>{0}));
}

TEST(ArcLength, InterpolationIsLinearAndClampedAndTakesTheEndOfAFlatStretch) {
  const std::vector<double> x = {0, 1, 1, 3}, y = {10, 20, 30, 50};
  EXPECT_EQ(interpolateIncreasing(x, y, -1.0), 10.0);
  EXPECT_EQ(interpolateIncreasing(x, y, 0.5), 15.0);
  EXPECT_EQ(interpolateIncreasing(x, y, 1.0), 30.0) << "x repeats: the last of the repeat";
  EXPECT_EQ(interpolateIncreasing(x, y, 2.0), 40.0);
  EXPECT_EQ(interpolateIncreasing(x, y, 9.0), 50.0);
}

TEST(ArcLength, CircleLengthAndItsInverse) {
  const double r = 7.0;
  auto circle = [&](double t) { return Point3(r * std::cos(t), r * std::sin(t), 0.0); };
  const ArcLengthTable table = ArcLengthTable::sampled(uniform(0.0, 2 * M_PI, 4096), circle);
  // Chords fall short of the arc by about (2πr)·h²/24 with h = 2π/4096.
  EXPECT_NEAR(table.length(), 2 * M_PI * r, 2 * M_PI * r * 1e-6);
  EXPECT_NEAR(table.parameterAt(0.25 * table.length()), 0.5 * M_PI, 1e-12);
  EXPECT_NEAR(table.lengthAt(M_PI), 0.5 * table.length(), 1e-9);
  EXPECT_EQ(table.parameterAt(-1.0), 0.0);
  EXPECT_EQ(table.parameterAt(1e9), table.parameters().back());
}

TEST(ArcLength, UnevenSpeedIsWalkedByLengthNotByParameter) {
  // C(t) = (t², 0, 0): arc length t², so length s is reached at t = √s.
  const ArcLengthTable table = ArcLengthTable::sampled(uniform(0.0, 1.0, 1000), [](double t) { return Point3(t * t, 0, 0); });
  EXPECT_NEAR(table.length(), 1.0, 1e-15);
  for (double s : {0.01, 0.25, 0.5, 0.81})
    EXPECT_NEAR(table.parameterAt(s), std::sqrt(s), 1e-3 * std::sqrt(s)) << s;
  EXPECT_NEAR(table.lengthAt(0.5), 0.25, 1e-6);
}

TEST(ArcLength, PointAtArcFractionOfAPolylineWithARepeatedPoint) {
  const std::vector<Point3> l = {{0, 0, 0}, {3, 0, 0}, {3, 0, 0}, {3, 1, 0}};
  EXPECT_EQ(pointAtArcFraction(l, 0.0), Point3(0, 0, 0));
  EXPECT_TRUE(pointAtArcFraction(l, 0.5).isApprox(Point3(2, 0, 0)));
  EXPECT_TRUE(pointAtArcFraction(l, 0.875).isApprox(Point3(3, 0.5, 0)));
  EXPECT_EQ(pointAtArcFraction(l, 2.0), Point3(3, 1, 0)) << "clamped to the end";
  EXPECT_EQ(pointAtArcFraction({{1, 2, 3}}, 0.5), Point3(1, 2, 3));
}

}  // namespace
}  // namespace bodymodel
