// The correction's geometry: the smoothing spline keeps within its tolerance, and the map moves
// the edges and the midline by what the correction says.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/photo_correction.hpp"

using namespace bodymodel;

TEST(PhotoCorrectionGeometry, SmoothingSplineKeepsWithinItsToleranceAndRemovesNoise) {
  std::vector<double> truth, noisy;
  for (int i = 0; i < 200; ++i) {
    const double x = i;
    truth.push_back(3.0 * std::pow(std::max(0.0, (x - 60.0) / 140.0), 3.0));
    noisy.push_back(truth.back() + 0.05 * std::sin(1.7 * i) * std::cos(0.9 * i));
  }
  const std::vector<double> smooth = smoothWithin(noisy, 0.06);
  double worstToData = 0.0, worstToTruth = 0.0;
  for (std::size_t i = 0; i < smooth.size(); ++i) {
    worstToData = std::max(worstToData, std::abs(smooth[i] - noisy[i]));
    worstToTruth = std::max(worstToTruth, std::abs(smooth[i] - truth[i]));
  }
  EXPECT_LE(worstToData, 0.06 + 1e-9);
  EXPECT_LT(worstToTruth, 0.04);  // closer to the smooth truth than the data (±0.05)
}

TEST(PhotoCorrectionGeometry, TheMapMovesTheEdgesAndTheMidlineAsStated) {
  CurveCorrection c;
  c.stepMm = 1.0;
  for (int i = 0; i <= 10; ++i) {
    CorrectionStation s;
    s.xMm = i;
    s.modelDorsalZ = 5.0;
    s.modelVentralZ = -7.0;
    s.dorsalMm = 0.5;
    s.ventralMm = -1.5;  // the belly 2 mm lower relative to the back
    c.profile.push_back(s);
  }
  c.maxMoveMm = 1.5;
  EXPECT_NEAR(c.apply({4.5, 1.0, 5.0}).z(), 5.5, 1e-12);
  EXPECT_NEAR(c.apply({4.5, -1.0, -7.0}).z(), -8.5, 1e-12);
  EXPECT_NEAR(c.apply({4.5, 2.0, -1.0}).z(), -1.0 + 0.5 + 0.25 * (-2.0), 1e-12);  // the midline moves by o
  EXPECT_NEAR(c.apply({4.5, 0.0, 9.0}).z(), 9.5, 1e-12);                          // above the back: Δd
  const Point3 p = c.apply({4.5, 2.0, 0.0});
  EXPECT_EQ(p.x(), 4.5);
  EXPECT_EQ(p.y(), 2.0);
}
