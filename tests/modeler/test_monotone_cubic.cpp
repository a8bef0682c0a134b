// The monotone cubic of the sweep's blend: through its data, never beyond it, C1.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "../../modeler/src/monotone_cubic.hpp"

namespace bodymodel::detail {
namespace {

const std::vector<double> kX = {0.0, 0.1, 0.15, 0.5, 0.55, 1.0};  // uneven, as stations are

TEST(MonotoneCubic, PassesThroughTheDataAndHoldsTheEndValuesOutside) {
  const std::vector<double> y = {1.0, 3.0, 2.0, 2.5, 7.0, 7.0};
  const std::vector<double> m = monotoneSlopes(kX, y);
  for (std::size_t k = 0; k < kX.size(); ++k) EXPECT_NEAR(monotoneValue(kX, y, m, kX[k]), y[k], 1e-15) << k;
  EXPECT_EQ(monotoneValue(kX, y, m, -1.0), 1.0);
  EXPECT_EQ(monotoneValue(kX, y, m, 2.0), 7.0);
}

TEST(MonotoneCubic, NeverOvershootsItsNeighboursAndIsFlatAtExtrema) {
  const std::vector<double> y = {0.0, 1.0, 0.2, 0.2, 5.0, 4.0};  // a peak, a plateau, a jump
  const std::vector<double> m = monotoneSlopes(kX, y);
  EXPECT_EQ(m[1], 0.0) << "local maximum";
  EXPECT_EQ(m[2], 0.0) << "start of the plateau";
  EXPECT_EQ(m.front(), 0.0);
  EXPECT_EQ(m.back(), 0.0);
  for (std::size_t k = 1; k < kX.size(); ++k)
    for (int q = 0; q <= 100; ++q) {
      const double at = kX[k - 1] + (kX[k] - kX[k - 1]) * q / 100.0, value = monotoneValue(kX, y, m, at);
      EXPECT_GE(value, std::min(y[k - 1], y[k]) - 1e-12) << at;
      EXPECT_LE(value, std::max(y[k - 1], y[k]) + 1e-12) << at;
    }
}

TEST(MonotoneCubic, MonotoneDataGiveAMonotoneC1Curve) {
  const std::vector<double> y = {0.0, 0.05, 0.5, 0.52, 0.9, 1.0};
  const std::vector<double> m = monotoneSlopes(kX, y);
  double previous = -1.0;
  for (int i = 0; i <= 2000; ++i) {
    const double value = monotoneValue(kX, y, m, i / 2000.0);
    EXPECT_GE(value, previous) << i;
    previous = value;
  }
  // The slope is continuous across every interior node and equals m there.
  const double h = 1e-7;
  for (std::size_t k = 1; k + 1 < kX.size(); ++k) {
    const double left = (monotoneValue(kX, y, m, kX[k]) - monotoneValue(kX, y, m, kX[k] - h)) / h;
    const double right = (monotoneValue(kX, y, m, kX[k] + h) - monotoneValue(kX, y, m, kX[k])) / h;
    EXPECT_NEAR(left, m[k], 1e-4 * (1 + std::abs(m[k]))) << k;
    EXPECT_NEAR(right, m[k], 1e-4 * (1 + std::abs(m[k]))) << k;
  }
}

TEST(MonotoneCubic, BlendWeightsMixVectorsLikeValues) {
  const std::vector<double> x = {0.0, 2.0};
  const Hermite w = hermiteAt(x, 0.5);
  EXPECT_EQ(w.k, 0u);
  EXPECT_NEAR(w.h00 + w.h01, 1.0, 1e-15) << "the value weights are a partition of unity";
  const Eigen::Vector2d y0(1, 10), y1(3, 30), m0(0, 0), m1(4, 40);
  const Eigen::Vector2d b = blend(w, y0, m0, y1, m1);
  EXPECT_NEAR(b.x(), monotoneValue(x, {1, 3}, {0, 4}, 0.5), 1e-15);
  EXPECT_NEAR(b.y(), 10 * b.x(), 1e-12);
}

}  // namespace
}  // namespace bodymodel::detail
