// The simulated tracing against its ground truth: points on the truth surface within the noise,
// noise RMS, stylus spacing, stations, non-planar sections, the pose, units, determinism and
// the cast distortions.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <set>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/simulate/truth_bodies.hpp"

using namespace bodymodel;

namespace {
SimulateOptions noiseless() {
  SimulateOptions o;
  o.noiseMm = 0.0;
  return o;
}

const SimulatedCurveTruth* find(const SimulatedCast& cast, CurveRole role, int section = -1) {
  for (const auto& t : cast.truth)
    if (t.role == role && t.sectionIndex == section) return &t;
  return nullptr;
}
}  // namespace

TEST(SimulateCast, DefaultSessionIsTwoRailsThenFifteenSectionsSnoutToTail) {
  const SimulatedCast cast = simulateCast();
  ASSERT_EQ(cast.session.curves.size(), 17u);
  ASSERT_EQ(cast.truth.size(), 17u);
  EXPECT_EQ(cast.session.curves[0].name, "dorsal rail");
  EXPECT_EQ(cast.session.curves[0].role, CurveRole::DorsalRail);
  EXPECT_EQ(cast.session.curves[1].name, "ventral rail");
  for (int k = 0; k < 15; ++k) {
    const auto& c = cast.session.curves[static_cast<std::size_t>(k) + 2];
    EXPECT_EQ(c.name, "section " + std::to_string(k + 1));
    EXPECT_EQ(c.role, CurveRole::Section);
    EXPECT_EQ(cast.truth[static_cast<std::size_t>(k) + 2].sectionIndex, k);
    EXPECT_EQ(c.points.size(), cast.truth[static_cast<std::size_t>(k) + 2].body.size());
  }
}

TEST(SimulateCast, TracedPointsLieWithinAFewSigmaOfTheTruthAfterUndoingThePose) {
  const SimulatedCast cast = simulateCast();
  const ParametricBody body(cast.body);
  const double sigma = cast.options.noiseMm / std::sqrt(3.0);
  double sumSq = 0.0, worst = 0.0;
  std::size_t n = 0;
  for (const auto& curve : cast.session.curves)
    for (const auto& p : curve.points) {
      const double d = body.distanceTo(digitizerToBody(cast, p.position));
      sumSq += d * d, worst = std::max(worst, d), ++n;
    }
  ASSERT_GT(n, 400u);
  EXPECT_LT(worst, 5.0 * sigma);
  // The distance to the surface is the normal component of the noise: RMS ≈ sigma per axis
  // (a little less near the rails' sharp edges, where the nearest point is not along the normal).
  EXPECT_NEAR(std::sqrt(sumSq / n) / sigma, 1.0, 0.2);
}

TEST(SimulateCast, NoiseRmsIsNoiseMmIn3D) {
  for (double noise : {0.2, 0.5}) {
    SimulateOptions o;
    o.noiseMm = noise;
    o.sectionCount = 30;
    const SimulatedCast cast = simulateCast(o);
    double sumSq = 0.0, sumX = 0.0;
    std::size_t n = 0;
    for (std::size_t c = 0; c < cast.truth.size(); ++c)
      for (std::size_t i = 0; i < cast.truth[c].cast.size(); ++i) {
        const Point3 e = digitizerToBody(cast, cast.session.curves[c].points[i].position) - cast.truth[c].cast[i];
        sumSq += e.squaredNorm(), sumX += e.x(), ++n;
      }
    EXPECT_NEAR(std::sqrt(sumSq / n), noise, 0.05 * noise);
    EXPECT_NEAR(sumX / n, 0.0, 4.0 * noise / std::sqrt(3.0 * n));  // unbiased
  }
}

TEST(SimulateCast, NoiselessPointsAreOnTheTruthSpacedOneToFourMm) {
  const SimulatedCast cast = simulateCast(noiseless());
  const ParametricBody body(cast.body);
  for (const auto& t : cast.truth) {
    for (std::size_t i = 0; i < t.body.size(); ++i) {
      EXPECT_LT((t.body[i] - t.cast[i]).norm(), 1e-12);  // no distortion by default
      EXPECT_LT(body.distanceTo(t.body[i]), 1e-5);
      if (i > 0) {
        const double gap = (t.body[i] - t.body[i - 1]).norm();
        EXPECT_GE(gap, 1.0);
        EXPECT_LE(gap, 4.0);
      }
    }
    if (t.role == CurveRole::Section) {
      const double closure = (t.body.front() - t.body.back()).norm();  // first point not repeated
      EXPECT_GE(closure, 1.0);
      EXPECT_LE(closure, 4.0);
      const Point3 dorsal = body.dorsalRail(t.body.front().x());
      EXPECT_LT((t.body.front() - dorsal).norm(), 2.5) << "section " << t.sectionIndex << " starts near the dorsal rail";
    } else {
      const Point3 snout = Point3::Zero(), tail(190, 0, 0);
      EXPECT_LT((t.body.front() - (t.reversed ? tail : snout)).norm(), 1e-9);
      EXPECT_LT((t.body.back() - (t.reversed ? snout : tail)).norm(), 1e-9);
      EXPECT_LT(std::abs(t.body[1].y()), 1e-12);
    }
  }
}

TEST(SimulateCast, StationsSpan3To105mmWithIntervals2To10mmDenserAtTheHead) {
  const SimulatedCast cast = simulateCast();
  ASSERT_EQ(cast.stationsMm.size(), 15u);
  EXPECT_DOUBLE_EQ(cast.stationsMm.front(), 3.0);
  EXPECT_DOUBLE_EQ(cast.stationsMm.back(), 105.0);
  for (std::size_t k = 1; k < 15; ++k) {
    const double d = cast.stationsMm[k] - cast.stationsMm[k - 1];
    EXPECT_GE(d, 2.0) << k;
    EXPECT_LE(d, 10.0) << k;
  }
  EXPECT_LT(cast.stationsMm[1] - cast.stationsMm[0], 0.5 * (cast.stationsMm[14] - cast.stationsMm[13]));
  for (int n : {2, 7, 60}) {
    SimulateOptions o;
    o.sectionCount = n;
    const SimulatedCast c = simulateCast(o);
    ASSERT_EQ(c.stationsMm.size(), static_cast<std::size_t>(n));
    EXPECT_DOUBLE_EQ(c.stationsMm.front(), 3.0);
    EXPECT_DOUBLE_EQ(c.stationsMm.back(), 105.0);
    for (std::size_t k = 1; k < c.stationsMm.size(); ++k) EXPECT_GT(c.stationsMm[k], c.stationsMm[k - 1]);
  }
}

TEST(SimulateCast, SectionsAreNotPlanarTheirXWobblesAboutOneMm) {
  const SimulatedCast cast = simulateCast(noiseless());
  for (const auto& t : cast.truth) {
    if (t.role != CurveRole::Section) continue;
    Eigen::MatrixXd m(static_cast<Eigen::Index>(t.body.size()), 3);
    Point3 centre = Point3::Zero();
    for (const auto& p : t.body) centre += p;
    centre /= static_cast<double>(t.body.size());
    for (std::size_t i = 0; i < t.body.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = (t.body[i] - centre).transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinV);
    const Point3 normal = svd.matrixV().col(2);
    double offPlane = 0.0, lo = 1e9, hi = -1e9;
    for (const auto& p : t.body) {
      offPlane = std::max(offPlane, std::abs((p - centre).dot(normal)));
      lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
    }
    EXPECT_GT(offPlane, 0.2) << "section " << t.sectionIndex << " is planar";
    EXPECT_LT(hi - lo, 2.1);
    EXPECT_GT(hi - lo, 0.8);
    EXPECT_NEAR(0.5 * (hi + lo), t.stationMm, 1.0);
  }
}

TEST(SimulateCast, PoseIsARigidMotionAFewHundredMmAway) {
  const SimulatedCast a = simulateCast(), b = simulateCast([] { SimulateOptions o; o.seed = 2; return o; }());
  const Eigen::Matrix3d r = a.bodyToDigitizer.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_GE(a.bodyToDigitizer.translation().norm(), 200.0);
  EXPECT_LE(a.bodyToDigitizer.translation().norm(), 400.0);
  EXPECT_GT((a.bodyToDigitizer.matrix() - b.bodyToDigitizer.matrix()).norm(), 1.0);
}

TEST(SimulateCast, InchesAreTheSameCastDividedBy25_4) {
  SimulateOptions inches;
  inches.units = "in";
  const SimulatedCast mm = simulateCast(), in = simulateCast(inches);
  EXPECT_DOUBLE_EQ(in.mmPerFileUnit, 25.4);
  ASSERT_EQ(mm.session.curves.size(), in.session.curves.size());
  for (std::size_t c = 0; c < mm.session.curves.size(); ++c)
    for (std::size_t i = 0; i < mm.session.curves[c].points.size(); ++i)
      EXPECT_LT((in.session.curves[c].points[i].position * 25.4 - mm.session.curves[c].points[i].position).norm(), 1e-9);
}

TEST(SimulateCast, SameSeedSamePointsOtherSeedOtherPoints) {
  const SimulatedCast a = simulateCast(), b = simulateCast();
  SimulateOptions o;
  o.seed = 7;
  const SimulatedCast c = simulateCast(o);
  ASSERT_EQ(a.session.curves.size(), b.session.curves.size());
  for (std::size_t k = 0; k < a.session.curves.size(); ++k) {
    ASSERT_EQ(a.session.curves[k].points.size(), b.session.curves[k].points.size());
    for (std::size_t i = 0; i < a.session.curves[k].points.size(); ++i)
      EXPECT_EQ(a.session.curves[k].points[i].position, b.session.curves[k].points[i].position);
  }
  EXPECT_GT((a.session.curves[0].points[3].position - c.session.curves[0].points[3].position).norm(), 1.0);
}

TEST(SimulateCast, ShuffleKeepsTheCurvesAndTheirTruthTogether) {
  SimulateOptions o;
  o.shuffleCurves = true;
  const SimulatedCast plain = simulateCast(), shuffled = simulateCast(o);
  ASSERT_EQ(shuffled.session.curves.size(), 17u);
  std::set<std::string> names;
  bool moved = false;
  for (std::size_t i = 0; i < shuffled.session.curves.size(); ++i) {
    const auto& curve = shuffled.session.curves[i];
    names.insert(curve.name);
    moved = moved || curve.name != plain.session.curves[i].name;
    // The same curve in the plain order has the same points.
    for (const auto& p : plain.session.curves)
      if (p.name == curve.name) {
        ASSERT_EQ(p.points.size(), curve.points.size());
        EXPECT_EQ(p.points.front().position, curve.points.front().position);
      }
    EXPECT_EQ(shuffled.truth[i].role, curve.role);
  }
  EXPECT_EQ(names.size(), 17u);
  EXPECT_TRUE(moved);
}

TEST(SimulateCast, DirectionsAreSeededOrFixed) {
  int reversedRails = 0, reversedSections = 0, rails = 0, sections = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SimulateOptions o;
    o.seed = seed;
    for (const auto& t : simulateCast(o).truth) {
      const bool section = t.role == CurveRole::Section;
      (section ? sections : rails)++;
      (section ? reversedSections : reversedRails) += t.reversed ? 1 : 0;
    }
  }
  EXPECT_GT(reversedRails, 0);
  EXPECT_LT(reversedRails, rails);
  EXPECT_GT(reversedSections, 0);
  EXPECT_LT(reversedSections, sections);
  SimulateOptions fixed = noiseless();
  fixed.randomDirections = false;
  for (const auto& t : simulateCast(fixed).truth) {
    EXPECT_FALSE(t.reversed);
    if (t.role == CurveRole::Section) {
      EXPECT_GT(t.body[1].y(), t.body[0].y());  // toward +y
    }
  }
}

TEST(SimulateCast, BendMovesTheTailTipByBendMmAndLeavesTheHeadAlone) {
  for (double bend : {5.0, -8.0}) {
    SimulateOptions o = noiseless();
    o.bendMm = bend;
    const SimulatedCast cast = simulateCast(o);
    for (CurveRole role : {CurveRole::DorsalRail, CurveRole::VentralRail}) {
      const SimulatedCurveTruth* rail = find(cast, role);
      ASSERT_NE(rail, nullptr);
      const std::size_t tip = rail->reversed ? 0 : rail->body.size() - 1;
      EXPECT_LT((rail->cast[tip] - rail->body[tip] - Point3(0, 0, bend)).norm(), 1e-9);
      for (std::size_t i = 0; i < rail->body.size(); ++i)
        if (rail->body[i].x() <= 50.0) {
          EXPECT_LT((rail->cast[i] - rail->body[i]).norm(), 1e-12);
        }
    }
    const SimulatedCurveTruth* last = find(cast, CurveRole::Section, 14);
    double moved = 0.0;
    for (std::size_t i = 0; i < last->body.size(); ++i) moved += (last->cast[i] - last->body[i]).z() / bend;
    EXPECT_GT(moved / static_cast<double>(last->body.size()), 0.01);  // the section at 105 mm moves with the bend
  }
}

TEST(SimulateCast, DistensionDropsTheBellyByThatFractionOfHeight) {
  SimulateOptions o = noiseless();
  o.distension = 0.04;
  const SimulatedCast cast = simulateCast(o);
  const ParametricBody body(cast.body);
  const SimulatedCurveTruth* ventral = find(cast, CurveRole::VentralRail);
  const SimulatedCurveTruth* dorsal = find(cast, CurveRole::DorsalRail);
  double deepest = 0.0;
  for (std::size_t i = 0; i < ventral->body.size(); ++i) {
    const double drop = ventral->body[i].z() - ventral->cast[i].z();
    const double x = ventral->body[i].x();
    EXPECT_LE(drop, 0.04 * body.height(x) + 1e-12);
    if (x < 25.0 || x > 60.0) {
      EXPECT_EQ(drop, 0.0) << x;
    }
    deepest = std::max(deepest, drop / body.height(x));
  }
  EXPECT_GT(deepest, 0.035);
  for (std::size_t i = 0; i < dorsal->body.size(); ++i) EXPECT_LT((dorsal->cast[i] - dorsal->body[i]).norm(), 1e-12);
}

TEST(SimulateCast, RejectsImpossibleOptionsWithAnInputError) {
  auto kindOf = [](SimulateOptions o) {
    try {
      simulateCast(o);
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::Internal;
  };
  SimulateOptions o;
  o.sectionCount = 1;
  EXPECT_EQ(kindOf(o), ErrorKind::Input);
  o = {};
  o.sectionCount = 61;
  EXPECT_EQ(kindOf(o), ErrorKind::Input);
  o = {};
  o.units = "cm";
  EXPECT_EQ(kindOf(o), ErrorKind::Input);
  o = {};
  o.noiseMm = -0.1;
  EXPECT_EQ(kindOf(o), ErrorKind::Input);
  o = {};
  o.distension = std::nan("");
  EXPECT_EQ(kindOf(o), ErrorKind::Input);
}

TEST(SimulateCast, OtherSpeciesGetTheirBodyAndDistortionsScaledToTheirLength) {
  SimulateOptions o = noiseless();
  o.species = "stout";
  o.bendMm = -6.0;
  o.distension = 0.1;
  const SimulatedCast cast = simulateCast(o);
  EXPECT_DOUBLE_EQ(cast.body.lengthMm, stoutParameters().lengthMm);
  const ParametricBody body(cast.body);
  const double L = body.length();
  const SimulatedCurveTruth* ventral = find(cast, CurveRole::VentralRail);
  const SimulatedCurveTruth* dorsal = find(cast, CurveRole::DorsalRail);
  ASSERT_NE(ventral, nullptr);
  ASSERT_NE(dorsal, nullptr);
  double deepest = 0.0;
  for (std::size_t i = 0; i < ventral->body.size(); ++i) {
    const double x = ventral->body[i].x();
    const double moved = (ventral->cast[i] - ventral->body[i]).norm();
    if (x < L * 25.0 / 190.0) {
      EXPECT_EQ(moved, 0.0) << x;  // ahead of the belly: untouched
    } else if (x < L * 50.0 / 190.0) {
      deepest = std::max(deepest, (ventral->body[i].z() - ventral->cast[i].z()) / body.height(x));
    }
  }
  EXPECT_GT(deepest, 0.085);  // the bump peaks at x = 42.5/190 L with 0.1 of the height (less the weight at the rail: none)
  const std::size_t tip = dorsal->reversed ? 0 : dorsal->body.size() - 1;
  EXPECT_LT((dorsal->cast[tip] - dorsal->body[tip] - Point3(0, 0, -6.0)).norm(), 1e-9);
  o.species = "carp";
  EXPECT_THROW(simulateCast(o), Error);
}

TEST(SimulateCast, LateralBendMovesTheTailTipSidewaysAndLeavesTheLateralOutline) {
  SimulateOptions o = noiseless();
  o.lateralBendMm = 5.0;
  const SimulatedCast cast = simulateCast(o);
  const double x0 = cast.body.lengthMm * 50.0 / 190.0;
  for (CurveRole role : {CurveRole::DorsalRail, CurveRole::VentralRail}) {
    const SimulatedCurveTruth* rail = find(cast, role);
    ASSERT_NE(rail, nullptr);
    const std::size_t tip = rail->reversed ? 0 : rail->body.size() - 1;
    EXPECT_LT((rail->cast[tip] - rail->body[tip] - Point3(0, 5.0, 0)).norm(), 1e-9);
    for (std::size_t i = 0; i < rail->body.size(); ++i) {
      EXPECT_DOUBLE_EQ(rail->cast[i].z(), rail->body[i].z());  // the rails lie at y = 0: only y changes
      if (rail->body[i].x() <= x0) {
        EXPECT_LT((rail->cast[i] - rail->body[i]).norm(), 1e-12);
      }
    }
  }
  o.lateralBendMm = 60.0;
  EXPECT_THROW(simulateCast(o), Error);
}
