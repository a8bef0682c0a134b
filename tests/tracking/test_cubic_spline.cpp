// Not-a-knot cubic spline: through the knots exactly, lines and parabolas for 2 and 3 knots,
// cubics reproduced, and scipy's CubicSpline (tests/data/tracking/cubic_spline.json).
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/cubic_spline.hpp"
#include "tracking/tracking_test_util.hpp"

namespace bodymodel::tracking {
namespace {

using testing::eigenMatrix;
using testing::loadReference;
using testing::relativeDifference;
using testing::vectorOf;

Eigen::MatrixXd column(std::initializer_list<double> values) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(values.size()), 1);
  Eigen::Index i = 0;
  for (double v : values) m(i++, 0) = v;
  return m;
}

TEST(CubicSpline, PassesExactlyThroughTheKnots) {
  const std::vector<double> knots = {-3.0, 0.5, 1.0, 8.0, 8.125, 20.0, 21.0};
  Eigen::MatrixXd values(7, 3);
  values << 1, 2, 3, -4.25, 5, 0.1, 7, -8, 9.5, 0.3, 11, -12, 13.75, 0, 1e-3, 2, 3, 4, -5, 6, 7;
  const CubicSpline spline(knots, values);
  for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_EQ(spline(knots[i]), values.row(static_cast<Eigen::Index>(i)));
}

TEST(CubicSpline, TwoKnotsGiveTheStraightLine) {
  const CubicSpline spline({2.0, 6.0}, column({1.0, 9.0}));
  for (double x : {-1.0, 2.0, 3.0, 4.5, 6.0, 7.0}) EXPECT_NEAR(spline(x)[0], 1.0 + 2.0 * (x - 2.0), 1e-13) << x;
}

TEST(CubicSpline, ThreeKnotsGiveTheParabolaThroughThem) {
  auto parabola = [](double x) { return 0.75 * x * x - 2.0 * x + 5.0; };
  const CubicSpline spline({-1.0, 0.5, 4.0}, column({parabola(-1.0), parabola(0.5), parabola(4.0)}));
  for (double x = -3.0; x <= 6.0; x += 0.37) EXPECT_NEAR(spline(x)[0], parabola(x), 1e-12) << x;
}

TEST(CubicSpline, NotAKnotReproducesACubic) {
  // A cubic satisfies every not-a-knot condition, so the spline is that cubic, even for
  // uneven knots and outside them.
  auto cubic = [](double x) { return 0.02 * x * x * x - 0.5 * x * x + 3.0 * x - 7.0; };
  for (const std::vector<double>& knots : {std::vector<double>{0, 1, 2, 3}, std::vector<double>{-4, -3.5, 0, 2, 9, 9.5, 15}}) {
    Eigen::MatrixXd values(static_cast<Eigen::Index>(knots.size()), 1);
    for (std::size_t i = 0; i < knots.size(); ++i) values(static_cast<Eigen::Index>(i), 0) = cubic(knots[i]);
    const CubicSpline spline(knots, values);
    for (double x = knots.front() - 2; x <= knots.back() + 2; x += 0.29) EXPECT_NEAR(spline(x)[0], cubic(x), 1e-10) << x;
  }
}

TEST(CubicSpline, MatchesScipyCubicSpline) {
  const nlohmann::json reference = loadReference("cubic_spline.json");
  double worst = 0.0;
  for (const auto& c : reference["cases"]) {
    const std::vector<double> knots = vectorOf(c["x"]);
    SCOPED_TRACE(::testing::Message() << knots.size() << " knots");
    const CubicSpline spline(knots, eigenMatrix(c["y"]));
    const double difference = relativeDifference(spline.evaluate(vectorOf(c["at"])), eigenMatrix(c["values"]));
    EXPECT_LE(difference, 1e-12);
    worst = std::max(worst, difference);
  }
  std::printf("largest difference to scipy's CubicSpline, relative to the largest value: %.3g\n", worst);
}

TEST(CubicSpline, BadKnotsAreErrors) {
  EXPECT_THROW(CubicSpline({1.0}, column({1.0})), Error);
  EXPECT_THROW(CubicSpline({1.0, 1.0}, column({1.0, 2.0})), Error);
  EXPECT_THROW(CubicSpline({2.0, 1.0, 3.0}, column({1.0, 2.0, 3.0})), Error);
  EXPECT_THROW(CubicSpline({1.0, NAN}, column({1.0, 2.0})), Error);
  EXPECT_THROW(CubicSpline({1.0, 2.0}, column({1.0, NAN})), Error);
  EXPECT_THROW(CubicSpline({1.0, 2.0, 3.0}, column({1.0, 2.0})), Error);
  EXPECT_THROW(CubicSpline({0.0, 1e-310, 5.0, 6.0}, column({0.0, 1e6, 0.0, 1.0})), Error);  // slopes overflow
}

}  // namespace
}  // namespace bodymodel::tracking
