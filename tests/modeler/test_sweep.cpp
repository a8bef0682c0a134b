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

INSTANTIATE_TEST_SUITE_P(Seeds, SweepAgainstTruth,
                         ::testing::Values(Case{1, 15, "mm"}, Case{2, 15, "in"}, Case{3, 5, "mm"}, Case{4, 40, "mm"},
                                           Case{5, 25, "in"}, Case{6, 10, "mm"}));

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
