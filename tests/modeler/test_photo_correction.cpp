// The correction's geometry: the smoothing spline keeps within its tolerance, and the map moves
// the edges and the midline by what the correction says.
#include <gtest/gtest.h>

#include <cmath>

#include <limits>

#include "../../modeler/src/correction_steps.hpp"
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

TEST(PhotoCorrectionGeometry, FlaggedValuesAreInterpolatedBetweenTheirNeighboursAndHeldAtTheEnds) {
  std::vector<double> v = {9.0, 1.0, 7.0, 7.0, 4.0, 8.0};
  detail::interpolateFlagged(v, {true, false, true, true, false, true});
  const std::vector<double> expected = {1.0, 1.0, 2.0, 3.0, 4.0, 4.0};
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(v[i], expected[i]) << i;
  std::vector<double> none = {5.0, 6.0};
  detail::interpolateFlagged(none, {true, true});  // nothing measured: left as it is
  EXPECT_DOUBLE_EQ(none[0], 5.0);
  EXPECT_DOUBLE_EQ(none[1], 6.0);
}

// The silhouette leaves out the points where a grid line runs along the edge and joins their
// neighbours: the chord cuts the convex belly short (here by up to 0.5 mm). That stretch of the
// ventral edge is not measured; the dorsal edge above it is.
TEST(PhotoCorrectionGeometry, AnEdgeBridgedOverLeftOutPointsIsNotMeasured) {
  std::vector<Eigen::Vector2d> model, photo;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {  // an ellipse 100 mm long, 20 mm high: dorsal snout → tail,
    const double t = M_PI * i / n;  // then ventral tail → snout
    model.emplace_back(50.0 - 50.0 * std::cos(t), 10.0 * std::sin(t));
  }
  for (int i = 1; i < n; ++i) {
    const double t = M_PI * i / n;
    model.emplace_back(50.0 + 50.0 * std::cos(t), -10.0 * std::sin(t));
  }
  for (const auto& p : model)
    if (p.y() > 0.0 || std::abs(p.x() - 50.0) > 16.0) photo.push_back(p);  // the belly over x 34–66 left out
  std::vector<double> stations;
  for (int x = 0; x <= 100; ++x) stations.push_back(x);
  const auto measured = [&](double maxBridgeMm) {
    return detail::measureEdgeDifferences(model, photo, stations, 5.0, 95.0, 1.0, 1e-6, maxBridgeMm);
  };
  const detail::EdgeDifferences bridged = measured(2.0), chord = measured(std::numeric_limits<double>::infinity());
  double worstBridged = 0.0, worstChord = 0.0, worstDorsal = 0.0;
  for (std::size_t k = 0; k < bridged.stations.size(); ++k) {
    worstBridged = std::max(worstBridged, std::abs(bridged.lower[k]));
    worstChord = std::max(worstChord, std::abs(chord.lower[k]));
    worstDorsal = std::max(worstDorsal, std::abs(bridged.upper[k]));
  }
  EXPECT_GT(worstChord, 0.4);     // the chord, measured, is a false 0.5 mm belly
  EXPECT_LT(worstBridged, 0.01);  // not measured: interpolated from its neighbours, ~0
  EXPECT_LT(worstDorsal, 0.01);
  EXPECT_GE(bridged.bridgedLower, 30);
  EXPECT_EQ(bridged.bridgedUpper, 0);
}
