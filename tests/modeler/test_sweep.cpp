// The sweep against ground truth: simulated casts of the parametric A. albifrons (several
// seeds, mm and inches, 5 to 40 sections), and the analytic spindle.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/sweep.hpp"
#include "modeler/synthetic_session.hpp"

using namespace bodymodel;

namespace {

struct TruthComparison {
  double rms = 0, max = 0;       // truth samples -> surface
  double backRms = 0, backMax = 0;  // surface samples -> truth
};

// Puts a simulated session into mm (as the importers would) and runs the curve model.
CurveSet curvesOf(const SimulatedCast& cast) {
  DigitizedSession s = cast.session;
  for (auto& c : s.curves)
    for (auto& p : c.points) p.position *= cast.mmPerFileUnit;
  return buildCurveSet(s);
}

TruthComparison compareWithTruth(const SimulatedCast& cast, const CurveSet& curves, const BodySurface& body) {
  const ParametricBody truth(cast.body);
  // our body frame -> truth body frame
  const Eigen::Isometry3d oursToTruth = cast.bodyToDigitizer.inverse() * curves.digitizerToBody.inverse();
  const SurfaceDistance distance(*body.surface);
  TruthComparison c;
  double sum = 0;
  int count = 0;
  constexpr int kAround = 96, kAlong = 400;
  for (int j = 1; j < kAlong; ++j)
    for (int i = 0; i < kAround; ++i) {
      const Point3 p = oursToTruth.inverse() * truth.truthPoint(double(i) / kAround, double(j) / kAlong);
      const double d = distance(p);
      sum += d * d;
      c.max = std::max(c.max, d);
      ++count;
    }
  c.rms = std::sqrt(sum / count);
  sum = 0;
  count = 0;
  for (int j = 1; j < 120; ++j)
    for (int i = 0; i < 48; ++i) {
      const gp_Pnt q = body.surface->Value(i / 48.0, j / 120.0);
      const double d = truth.distanceTo(oursToTruth * Point3(q.X(), q.Y(), q.Z()));
      sum += d * d;
      c.backMax = std::max(c.backMax, d);
      ++count;
    }
  c.backRms = std::sqrt(sum / count);
  return c;
}

struct Case {
  std::uint64_t seed;
  int sections;
  const char* units;
};

void PrintTo(const Case& c, std::ostream* os) { *os << "seed " << c.seed << ", " << c.sections << " sections, " << c.units; }

class SweepAgainstTruth : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(SweepAgainstTruth, SurfaceMatchesTheTruthAndTheRawPoints) {
  SimulateOptions o;
  o.seed = GetParam().seed;
  o.sectionCount = GetParam().sections;
  o.units = GetParam().units;
  const SimulatedCast cast = simulateCast(o);
  const CurveSet curves = curvesOf(cast);
  const BodySurface body = sweepSurface(curves);
  ASSERT_FALSE(body.surface.IsNull());
  EXPECT_TRUE(body.surface->IsUPeriodic());
  const TruthComparison t = compareWithTruth(cast, curves, body);
  RecordProperty("truth_rms_mm", std::to_string(t.rms));
  RecordProperty("truth_max_mm", std::to_string(t.max));
  std::printf("seed %llu sections %d %s: truth->surface rms %.3f max %.3f; surface->truth rms %.3f max %.3f; raw rms %.3f max %.3f; "
              "grid fit %.4f curves %.3f; %dx%d poles\n",
              static_cast<unsigned long long>(o.seed), o.sectionCount, o.units.c_str(), t.rms, t.max, t.backRms, t.backMax, body.raw.rmsMm,
              body.raw.maxMm, body.gridFitMaxMm, body.curveMaxMm, body.controlPointsAround, body.controlPointsAlong);
  EXPECT_LE(t.rms, 0.2);
  EXPECT_LE(t.max, 1.0);
  EXPECT_LE(t.backRms, 0.2);
  EXPECT_LE(t.backMax, 1.0);
  EXPECT_LE(body.raw.rmsMm, o.noiseMm + 0.05);
  EXPECT_LE(body.gridFitMaxMm, 0.05);
  EXPECT_LE(body.curveMaxMm, 0.05);  // interpolates the faired rails and sections
}

// Named by their content ("seed1_15sections_mm"), so CTest's discovered names are stable.
INSTANTIATE_TEST_SUITE_P(Seeds, SweepAgainstTruth,
                         ::testing::Values(Case{1, 15, "mm"}, Case{2, 15, "in"}, Case{3, 5, "mm"}, Case{4, 40, "mm"},
                                           Case{5, 25, "in"}, Case{6, 10, "mm"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return "seed" + std::to_string(info.param.seed) + "_" + std::to_string(info.param.sections) +
                                  "sections_" + info.param.units;
                         });

TEST(Sweep, PolesCloseWithoutFolding) {
  // Near each pole the rings must shrink monotonically: along the dorsal and ventral meridians
  // the distance from the pole grows with v (a fold would run backwards).
  const SimulatedCast cast = simulateCast({});
  const BodySurface body = sweepSurface(curvesOf(cast));
  for (double u : {0.0, 0.25, 0.5, 0.75}) {
    const gp_Pnt snout = body.surface->Value(u, 0.0), tail = body.surface->Value(u, 1.0);
    double previousSnout = 0.0, previousTail = 0.0;
    for (int i = 1; i <= 200; ++i) {
      const double dv = 0.02 * i / 200.0;
      const double fromSnout = body.surface->Value(u, dv).Distance(snout);
      const double fromTail = body.surface->Value(u, 1.0 - dv).Distance(tail);
      EXPECT_GT(fromSnout, previousSnout) << "u " << u << " v " << dv;
      EXPECT_GT(fromTail, previousTail) << "u " << u << " v " << 1 - dv;
      previousSnout = fromSnout;
      previousTail = fromTail;
    }
  }
}

namespace {
using bodymodel::testing::makeSpindleSession;
using bodymodel::testing::SyntheticOptions;

// Half-width of the surface's ring at v: the largest |y| over u.
double halfWidthAt(const Geom_BSplineSurface& s, double v) {
  double w = 0;
  for (int i = 0; i < 256; ++i) w = std::max(w, std::abs(s.Value(i / 256.0, v).Y()));
  return w;
}
double heightAt(const Geom_BSplineSurface& s, double v) { return s.Value(0.0, v).Distance(s.Value(0.5, v)); }

// Scales the y of one section of a spindle session.
void widenSection(DigitizedSession& s, std::size_t curve, double factor) {
  for (auto& p : s.curves[curve].points) p.position.y() *= factor;
}
}  // namespace

TEST(Sweep, BlendDoesNotOvershootTheNeighbouringSections) {
  SyntheticOptions so;
  so.stations = {10, 25, 40, 55, 70, 85};
  DigitizedSession s = makeSpindleSession(so);
  widenSection(s, 4, 1.6);  // section 3 (x = 40) much wider than its neighbours
  const CurveSet curves = buildCurveSet(s);
  const BodySurface body = sweepSurface(curves);
  // normalized half-width (half-width / rail spacing) between stations stays within the neighbours'
  for (std::size_t k = 1; k < body.stations.size(); ++k) {
    const double a = halfWidthAt(*body.surface, body.stations[k - 1]) / heightAt(*body.surface, body.stations[k - 1]);
    const double b = halfWidthAt(*body.surface, body.stations[k]) / heightAt(*body.surface, body.stations[k]);
    for (int q = 1; q < 10; ++q) {
      const double v = body.stations[k - 1] + (body.stations[k] - body.stations[k - 1]) * q / 10.0;
      const double w = halfWidthAt(*body.surface, v) / heightAt(*body.surface, v);
      EXPECT_LE(w, std::max(a, b) + 2e-3) << "v " << v;
      EXPECT_GE(w, std::min(a, b) - 2e-3) << "v " << v;
    }
  }
  // and the wide section itself is reproduced
  EXPECT_NEAR(halfWidthAt(*body.surface, body.stations[2]), 1.6 * bodymodel::testing::spindleHalfWidth(40.0), 0.05);
}

TEST(Sweep, MaintainHeightKeepsTheWidthInMillimetres) {
  SyntheticOptions so;
  so.stations = {20, 60};
  DigitizedSession s = makeSpindleSession(so);
  const CurveSet curves = buildCurveSet(s);
  SweepOptions scaled, kept;
  kept.maintainHeight = true;
  const BodySurface a = sweepSurface(curves, scaled), b = sweepSurface(curves, kept);
  const double w20 = bodymodel::testing::spindleHalfWidth(20), w60 = bodymodel::testing::spindleHalfWidth(60);
  const double vMid = 0.5 * (a.stations[0] + a.stations[1]);
  const double xMid = a.surface->Value(0.0, vMid).X();
  // uniform scaling: width follows the rail spacing (the spindle's width is 0.35 of its height)
  EXPECT_NEAR(halfWidthAt(*a.surface, vMid), bodymodel::testing::spindleHalfWidth(xMid), 0.05);
  // maintain height: the width in mm blends between the two sections' widths, away from 0.35 h
  const double bw = halfWidthAt(*b.surface, vMid);
  EXPECT_GT(bw, std::min(w20, w60) - 0.05);
  EXPECT_LT(bw, std::max(w20, w60) + 0.05);
  EXPECT_GT(std::abs(bw - bodymodel::testing::spindleHalfWidth(xMid)), 0.2);
  // both keep the rails
  EXPECT_NEAR(heightAt(*a.surface, vMid), heightAt(*b.surface, vMid), 0.01);
}

TEST(Sweep, RebuildUsesExactlyTheAskedControlPoints) {
  const CurveSet curves = buildCurveSet(makeSpindleSession());
  SweepOptions o;
  o.controlPointsAround = 20;
  o.controlPointsAlong = 30;
  const BodySurface body = sweepSurface(curves, o);
  EXPECT_EQ(body.surface->NbUPoles(), 20);
  EXPECT_EQ(body.surface->NbVPoles(), 30);
  EXPECT_EQ(body.controlPointsAround, 20);
  EXPECT_EQ(body.controlPointsAlong, 30);
}

// Section 3 (curves[4]) with part of its right side (x = 30) traced backwards: the loop doubles
// back on itself. The sweep's error must name its line, say it folds and give `hint`.
namespace {
void expectFoldedSectionError(DigitizedSession s, const std::string& hint) {
  auto& ring = s.curves[4].points;
  std::reverse(ring.begin() + 4, ring.begin() + 10);
  try {
    sweepSurface(buildCurveSet(s));
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("synthetic.txt:" + std::to_string(s.curves[4].source.line)), std::string::npos) << what;
    EXPECT_NE(what.find("folds back on itself"), std::string::npos) << what;
    EXPECT_NE(what.find("would self-intersect"), std::string::npos) << what;
    EXPECT_NE(what.find(hint), std::string::npos) << what;
  }
}
}  // namespace

TEST(SweepBadInput, AFoldedSectionIsAClearErrorNamingIt) {
  expectFoldedSectionError(makeSpindleSession(), "trace it again so that it runs once around");
}

// A tail's blade, a section under 2 mm wide, folded: the hint says why, and what to do.
TEST(SweepBadInput, AThinFoldedSectionIsToldToBeLeftOutOrTracedAgain) {
  DigitizedSession s = makeSpindleSession();
  auto& ring = s.curves[4].points;
  double centreY = 0.0, lo = 1e300, hi = -1e300;
  for (const auto& p : ring) centreY += p.position.y() / static_cast<double>(ring.size());
  for (auto& p : ring) {
    p.position.y() = centreY + 0.1 * (p.position.y() - centreY);
    lo = std::min(lo, p.position.y()), hi = std::max(hi, p.position.y());
  }
  ASSERT_LT(hi - lo, 2.0);
  expectFoldedSectionError(s, "mm wide: so thin a section is folded by the stylus's own scatter; leave it out");
}

TEST(SweepBadInput, CrossingRailsAreAClearError) {
  SyntheticOptions so;
  so.stations = {10, 20, 80, 90};
  DigitizedSession s = makeSpindleSession(so);
  // between x = 35 and 65 the "ventral" rail rises above the dorsal one
  for (auto& p : s.curves[1].points) {
    const double x = p.position.x();
    if (x > 30 && x < 70) p.position.z() = bodymodel::testing::spindleDorsal(x) + 3.0 * std::sin(M_PI * (x - 30) / 40);
  }
  try {
    sweepSurface(buildCurveSet(s));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rails must not cross"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("synthetic.txt:"), std::string::npos) << e.what();
  }
}

TEST(SweepBadInput, ASeamThatCannotBePlacedIsAClearErrorNamingTheSection) {
  DigitizedSession s = makeSpindleSession();
  // section 3's whole right side pushed over to the left: both halves lie left of the rails
  auto& ring = s.curves[4].points;
  for (std::size_t i = 1; i < ring.size() / 2; ++i) ring[i].position.y() = -0.3 * std::abs(ring[i].position.y()) - 0.4;
  try {
    sweepSurface(buildCurveSet(s));
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("synthetic.txt:" + std::to_string(s.curves[4].source.line)), std::string::npos) << what;
    EXPECT_TRUE(what.find("cannot place the seam") != std::string::npos ||
                what.find("does not go once around the body") != std::string::npos) << what;
  }
}
