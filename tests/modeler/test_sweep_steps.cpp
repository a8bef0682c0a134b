// The sweep's steps one at a time (modeler/src/sweep_steps.hpp) on the analytic spindle: the
// rails tie each section's two contacts to one v and meet at the poles, the compatible
// sections start on the dorsal rail and reach the ventral one half way round, the grid
// reproduces every section at its station, and the fit honours the grid and the counts asked.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../modeler/src/sweep_steps.hpp"
#include "bodymodel/curve_model.hpp"
#include "modeler/synthetic_session.hpp"

namespace bodymodel::detail {
namespace {

const CurveSet& spindle() {
  static const CurveSet set = buildCurveSet(testing::makeSpindleSession());
  return set;
}

TEST(SweepSteps, RailsShareOneVAtEverySectionAndMeetAtThePoles) {
  const CurveSet& set = spindle();
  const RailPair rails(set);
  const std::vector<double> v = rails.stations();
  ASSERT_EQ(v.size(), set.sections.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_GT(v[k], k == 0 ? 0.0 : v[k - 1]);
    EXPECT_LT((rails.dorsal(v[k]) - set.sections[k].dorsal.point).norm(), 1e-3) << k;
    EXPECT_LT((rails.ventral(v[k]) - set.sections[k].ventral.point).norm(), 1e-3) << k;
  }
  EXPECT_LT(v.back(), 1.0);
  EXPECT_LT((rails.dorsal(0.0) - rails.ventral(0.0)).norm(), 1e-12) << "the snout is one point";
  EXPECT_LT((rails.dorsal(1.0) - rails.ventral(1.0)).norm(), 1e-12) << "the tail is one point";
  EXPECT_NEAR(rails.meanLength(), 0.5 * (set.dorsalRail.lengthMm + set.ventralRail.lengthMm), 1e-3);
}

TEST(SweepSteps, CompatibleSectionsStartOnTheDorsalRailAndGoRight) {
  const CurveSet& set = spindle();
  const RailPair rails(set);
  const std::vector<double> v = rails.stations();
  SweepOptions o;
  o.samplesAround = 64;
  const CompatibleSections c = sampleCompatibleSections(set, rails, v, o);
  ASSERT_EQ(c.shapes.size(), set.sections.size());
  for (std::size_t k = 0; k < c.shapes.size(); ++k) {
    const SectionShape& s = c.shapes[k];
    ASSERT_EQ(s.local.size(), 64u);
    EXPECT_LT((s.body[0] - rails.dorsal(v[k])).norm(), 1e-9) << "u = 0 on the dorsal rail";
    EXPECT_LT((s.body[32] - rails.ventral(v[k])).norm(), 1e-9) << "u = 1/2 on the ventral rail";
    EXPECT_NEAR(c.heights[k], (rails.dorsal(v[k]) - rails.ventral(v[k])).norm(), 1e-12);
    EXPECT_LT((s.local[0] - Point3(0, 0, 0.5)).norm(), 1e-9) << "normalized by the rail spacing";
    EXPECT_GT(s.local[16].y(), 0.0) << "toward the fish's right";
    EXPECT_LT(s.local[48].y(), 0.0);
    // equal arc length within each half
    const double first = (s.faired[1] - s.faired[0]).norm(), middle = (s.faired[9] - s.faired[8]).norm();
    EXPECT_NEAR(first, middle, 0.02 * middle) << k;
  }
}

TEST(SweepSteps, RowsHoldEveryStationAndElevenMoreInEachInterval) {
  const std::vector<double> stations = {0.1, 0.12, 0.5, 0.9};
  const std::vector<double> rows = sweptRows(100.0, stations, 0.5);  // 200 intervals of 0.5 mm
  EXPECT_EQ(rows.front(), 0.0);
  EXPECT_EQ(rows.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
  for (double s : stations) EXPECT_NE(std::find(rows.begin(), rows.end(), s), rows.end()) << s;
  for (std::size_t k = 1; k < stations.size(); ++k)
    EXPECT_GE(std::count_if(rows.begin(), rows.end(), [&](double r) { return r > stations[k - 1] && r < stations[k]; }), 11);
  EXPECT_GE(sweptRows(1.0, {0.5}, 0.5).size(), 41u) << "at least 40 intervals";
}

TEST(SweepSteps, AlongKnotsGiveEveryIntervalTwoKnotsOfItsOwn) {
  EXPECT_EQ(alongKnots(4, {}), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const std::vector<double> stations = {0.05, 0.06, 0.07, 0.6};
  const std::vector<double> knots = alongKnots(4, stations);
  for (std::size_t k = 1; k < stations.size(); ++k)
    EXPECT_GE(std::count_if(knots.begin(), knots.end(), [&](double t) { return t > stations[k - 1] && t < stations[k]; }), 2);
  EXPECT_EQ(knots.front(), 0.0);
  EXPECT_EQ(knots.back(), 1.0);
}

TEST(SweepSteps, TheGridReproducesEverySectionAtItsStationAndTheFitTheGrid) {
  const CurveSet& set = spindle();
  const RailPair rails(set);
  const std::vector<double> v = rails.stations();
  SweepOptions o;
  const CompatibleSections c = sampleCompatibleSections(set, rails, v, o);
  const SweptGrid g = buildSweptGrid(rails, c, v, o, set.dorsalRail.source);
  ASSERT_EQ(g.xyz[0].rows(), static_cast<Eigen::Index>(g.rows.size()));
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(std::find(g.rows.begin(), g.rows.end(), v[k]) - g.rows.begin());
    for (int j = 0; j < o.samplesAround; ++j)
      EXPECT_LT((Point3(g.xyz[0](r, j), g.xyz[1](r, j), g.xyz[2](r, j)) - c.shapes[k].body[j]).norm(), 1e-9);
  }
  for (int j = 0; j < o.samplesAround; ++j) EXPECT_EQ(Point3(g.xyz[0](0, j), g.xyz[1](0, j), g.xyz[2](0, j)), g.snout);

  const GridFit automatic = fitSweptGrid(g, v, o);
  EXPECT_LE(automatic.gridFitMaxMm, o.toleranceMm);
  EXPECT_EQ(automatic.surface->NbUPoles(), automatic.controlPointsAround);
  EXPECT_LT(curveDeviation(*automatic.surface, c, v, g.us, rails), 2 * o.toleranceMm);
  SweepOptions rebuild = o;
  rebuild.controlPointsAround = 16;
  rebuild.controlPointsAlong = 12;
  const GridFit fixed = fitSweptGrid(g, v, rebuild);
  EXPECT_EQ(fixed.surface->NbUPoles(), 16);
  EXPECT_EQ(fixed.surface->NbVPoles(), 12);
  EXPECT_GT(fixed.gridFitMaxMm, automatic.gridFitMaxMm) << "fewer control points fit the grid less closely";
}

TEST(SweepSteps, BehindTheLastSectionTheWidthFollowsTheLastSectionsRatioAndNeverGrowsAgain) {
  TailWidth t;  // a last section 10 mm wide and 20 mm tall, 40 mm from the tail tip
  t.lastCentre = Point3(100, 0, 0);
  t.towardTip = Point3::UnitX();
  t.reachMm = 40.0;
  t.lastWidthMm = 10.0;
  t.lastHeightMm = 20.0;
  t.ratioSlope = -0.01;  // width/height 0.5 there, falling by 0.1 every 10 mm
  t.minWidthMm = 0.4;
  TailWidth blade = t;
  blade.ratioSlope = -0.02;  // no width left 25 mm behind
  const double f0 = TailWidth::kMinFactor;
  EXPECT_NEAR(blade.factor(Point3(130, 0, 0), 10.0), f0, 1e-12) << "never thinner than kMinFactor of the carried shape";
  EXPECT_NEAR(blade.factor(Point3(139, 0, 0), 5.0), f0, 1e-12) << "as the rails close the factor holds: the rings nest";
  EXPECT_NEAR(blade.factor(Point3(139.5, 0, 0), 4.0, true), f0, 1e-12) << "where the rails close";
  EXPECT_NEAR(blade.factor(Point3(139.8, 0, 0), 2.0, true), 1.0 - (1.0 - f0) * 0.5, 1e-12) << "... the factor returns to 1 with the height";
  EXPECT_NEAR(blade.factor(Point3(139.9, 0, 0), 0.0, true), 1.0, 1e-12);
  blade = t;
  blade.ratioSlope = -0.02;
  blade.lastWidthMm = 0.5;  // a last section 0.5 mm wide, 20 mm tall: carried, 0.5 mm
  EXPECT_NEAR(blade.factor(Point3(120, 0, 0), 20.0), 0.4 / 0.5, 1e-12) << "a tall blade keeps its two sides apart";
  EXPECT_DOUBLE_EQ(t.factor(Point3(100, 0, 0), 20.0), 1.0) << "the last section itself";
  EXPECT_NEAR(t.factor(Point3(110, 0, 0), 10.0), 0.4 / 0.5, 1e-12) << "the height from the rails, the ratio from the trend";
  EXPECT_NEAR(t.factor(Point3(120, 0, 0), 16.0), f0, 1e-12) << "the trend (0.3 / 0.5) held at kMinFactor";
  EXPECT_NEAR(t.factor(Point3(135, 0, 0), 0.8), f0, 1e-12) << "the two sides' floor (0.4 mm, over the carried 0.4 mm) does not widen it again";
  EXPECT_NEAR(t.factor(Point3(140, 0, 0), 0.2), f0, 1e-12) << "where the rails close, the width closes with them";

  // On the spindle every section has one shape (its ratio does not change): the ratio is
  // carried, and the width shrinks with the rails as before.
  const CurveSet& set = spindle();
  const RailPair rails(set);
  const std::vector<double> v = rails.stations();
  SweepOptions o;
  const CompatibleSections c = sampleCompatibleSections(set, rails, v, o);
  TailWidth spindleTail = tailWidth(c, v, rails, rails.dorsal(1.0), o);
  EXPECT_NEAR(spindleTail.minWidthMm, 8 * o.toleranceMm, 1e-12);
  EXPECT_LE(spindleTail.ratioSlope, 0.0);
  for (double w = v.back(); w < 1.0; w += 0.01) {
    const Frame f = frameAt(rails, w);
    EXPECT_NEAR(spindleTail.factor(f.centre, f.height), 1.0, 0.02) << w;
  }
}


// A ring of 20 mm radius (local units of 20 mm: the rail spacing 40 mm), its samples past the
// ventral point (u = 1/2) stepped back around the centre by `backMm`.
std::vector<Point3> ringSteppedBackAtTheKeel(double backMm) {
  const int n = 64;
  std::vector<Point3> ring;
  for (int j = 0; j < n; ++j) {
    const double a = 2 * M_PI * j / n;
    ring.emplace_back(0.0, 0.5 * std::sin(a), 0.5 * std::cos(a));
  }
  for (int j = n / 2 + 1; j <= n / 2 + 3; ++j) {  // onto the right side again, by backMm
    const double a = M_PI - backMm / 20.0 * (j - n / 2) / 3.0;
    ring[j] = Point3(0.0, 0.5 * std::sin(a), 0.5 * std::cos(a));
  }
  return ring;
}

TEST(SweepSteps, AStepBackUnderTheToleranceAtAKeelIsStraightenedAndALargerOneIsLeft) {
  const double mm = 40.0;  // mm per local unit
  std::vector<Point3> small = ringSteppedBackAtTheKeel(0.04);
  const std::vector<Point3> before = small;
  straightenMicroFolds(small, mm, mm, 0.05);
  double previous = 0.0, moved = 0.0;
  for (std::size_t j = 1; j < small.size(); ++j) {
    double a = std::atan2(small[j].y(), small[j].z());
    if (a < 0) a += 2 * M_PI;
    EXPECT_GE(a, previous - 1e-12) << "sample " << j << " still steps back";
    previous = std::max(previous, a);
    EXPECT_NEAR(small[j].norm(), before[j].norm(), 1e-12) << "its distance from the centre is kept";
    moved = std::max(moved, mm * (small[j] - before[j]).norm());
  }
  EXPECT_GT(moved, 0.03);
  EXPECT_LE(moved, 0.0401);
  std::vector<Point3> large = ringSteppedBackAtTheKeel(0.2);
  const std::vector<Point3> unchanged = large;
  straightenMicroFolds(large, mm, mm, 0.05);
  for (std::size_t j = 0; j < large.size(); ++j) EXPECT_EQ(large[j], unchanged[j]) << "a fold of 0.2 mm is left for the error";
  // A sample just left of the seam (angle near 2π) puts every later one far behind: each is
  // within 0.05 mm of that ray's line, but on its far side, and is left for the error too.
  std::vector<Point3> seam = ringSteppedBackAtTheKeel(0.0);
  seam[1] = Point3(0.0, -0.0001, 0.5);
  const std::vector<Point3> asGiven = seam;
  straightenMicroFolds(seam, mm, mm, 0.05);
  for (std::size_t j = 0; j < seam.size(); ++j) EXPECT_EQ(seam[j], asGiven[j]) << "sample " << j;
}

}  // namespace
}  // namespace bodymodel::detail
