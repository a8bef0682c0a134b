// B-spline bases: partition of unity, end interpolation, periodic shift invariance, the two
// evaluators against each other and against finite differences, and OpenCASCADE's curves and
// surfaces made from a basis against the basis matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../modeler/src/occ_geometry.hpp"
#include "bodymodel/bspline_basis.hpp"

namespace bodymodel {
namespace {

std::vector<double> samples(int count, bool includeOne) {
  std::vector<double> t;
  for (int i = 0; i < count; ++i) t.push_back(double(i) / (includeOne ? count - 1 : count));
  return t;
}

TEST(BSplineBasis, KnotLayouts) {
  EXPECT_EQ(uniformBreaks(4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const BSplineBasis clamped = BSplineBasis::clamped({0, 0.2, 1}, 3);
  EXPECT_EQ(clamped.poles, 5);
  EXPECT_EQ(clamped.flatKnots, (std::vector<double>{0, 0, 0, 0, 0.2, 1, 1, 1, 1}));
  const BSplineBasis periodic = BSplineBasis::uniformPeriodic(4, 2);
  EXPECT_EQ(periodic.flatKnots, (std::vector<double>{-0.5, -0.25, 0, 0.25, 0.5, 0.75, 1, 1.25, 1.5}));
  EXPECT_EQ(periodic.breaks, uniformBreaks(4));
  EXPECT_EQ(sortedDistinct({0.5, 0, 1, 0.25, 0.5 + 1e-8, 0.25 - 1e-8}, 1e-7), (std::vector<double>{0, 0.25 - 1e-8, 0.5, 1}))
      << "the first of a close pair is kept";
  EXPECT_EQ(distinctKnots(clamped.flatKnots, 0.0, 1.0), (std::vector<double>{0, 0.2, 1}));
  EXPECT_EQ(distinctKnots({-1, 0, 0.5, 0.5 + 1e-14, 2}, 0.0, 1.0), (std::vector<double>{0, 0.5}));
}

TEST(BSplineBasis, RowsSumToOneAndAClampedBasisInterpolatesItsEnds) {
  for (const BSplineBasis& b : {BSplineBasis::uniformPeriodic(9, 3), BSplineBasis::clamped({0, 0.1, 0.15, 0.6, 1}, 3),
                                BSplineBasis::uniformClamped(12, 5)}) {
    const Eigen::MatrixXd m = b.matrix(samples(301, !b.periodic));
    ASSERT_EQ(m.cols(), b.poles);
    for (Eigen::Index i = 0; i < m.rows(); ++i) EXPECT_NEAR(m.row(i).sum(), 1.0, 1e-14) << i;
    EXPECT_GE(m.minCoeff(), 0.0);
    if (!b.periodic) {
      EXPECT_NEAR(m(0, 0), 1.0, 1e-15);
      EXPECT_NEAR(m(m.rows() - 1, b.poles - 1), 1.0, 1e-15);
    }
  }
}

TEST(BSplineBasis, PeriodicBasisShiftedByOneSpanActsOnTheNextPole) {
  const int n = 7;
  const BSplineBasis b = BSplineBasis::uniformPeriodic(n, 3);
  std::vector<double> t = samples(50, false), shifted;
  for (double x : t) shifted.push_back(std::fmod(x + 1.0 / n, 1.0));
  const Eigen::MatrixXd a = b.matrix(t), s = b.matrix(shifted);
  for (int pole = 0; pole < n; ++pole)
    EXPECT_LT((s.col((pole + 1) % n) - a.col(pole)).cwiseAbs().maxCoeff(), 1e-14) << pole;
}

TEST(BSplineBasis, TheTwoEvaluatorsAgreeAndTheDerivativesAreRight) {
  for (const BSplineBasis& b : {BSplineBasis::uniformPeriodic(10, 3), BSplineBasis::clamped({0, 0.3, 0.31, 0.7, 1}, 3),
                                BSplineBasis::uniformClamped(8, 2)}) {
    const int count = static_cast<int>(b.flatKnots.size()) - b.degree - 1;  // unwrapped functions
    for (double t : samples(97, !b.periodic)) {
      double occ[kMaxBSplineDegree + 1], N[kMaxBSplineDegree + 1], dN[kMaxBSplineDegree + 1];
      const int first = b.nonZero(t, occ);
      const int span = findSpan(b.flatKnots, count, b.degree, t);
      basisFunctions(b.flatKnots, b.degree, span, t, N, dN);
      ASSERT_EQ(first, span - b.degree) << t;
      for (int k = 0; k <= b.degree; ++k) EXPECT_NEAR(N[k], occ[k], 1e-15) << t;
      // Derivatives against central differences inside the span.
      const double h = 1e-6, lo = b.flatKnots[span], hi = b.flatKnots[span + 1];
      if (t - h < lo || t + h > hi) continue;
      double Np[kMaxBSplineDegree + 1], Nm[kMaxBSplineDegree + 1], unused[kMaxBSplineDegree + 1];
      basisFunctions(b.flatKnots, b.degree, span, t + h, Np, unused);
      basisFunctions(b.flatKnots, b.degree, span, t - h, Nm, unused);
      for (int k = 0; k <= b.degree; ++k) EXPECT_NEAR(dN[k], (Np[k] - Nm[k]) / (2 * h), 1e-5 * (1 + std::abs(dN[k]))) << t;
    }
  }
}

TEST(BSplineBasis, OpenCascadeCurvesAndSurfacesOfABasisFollowItsMatrix) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-10, 10);
  for (const BSplineBasis& b : {BSplineBasis::uniformPeriodic(11, 3), BSplineBasis::clamped({0, 0.25, 0.3, 1}, 3)}) {
    Eigen::MatrixX3d poles(b.poles, 3);
    for (Eigen::Index i = 0; i < poles.size(); ++i) poles.data()[i] = coordinate(rng);
    const Handle(Geom_BSplineCurve) curve = detail::makeOccCurve(b, poles);
    EXPECT_EQ(curve->IsPeriodic(), b.periodic);
    const std::vector<double> t = samples(40, !b.periodic);
    const Eigen::MatrixX3d mine = b.matrix(t) * poles;
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_LT((detail::toPoint(curve->Value(t[i])) - mine.row(static_cast<Eigen::Index>(i)).transpose()).norm(), 1e-12);
  }
  const BSplineBasis u = BSplineBasis::uniformPeriodic(8, 3), v = BSplineBasis::clamped({0, 0.5, 0.6, 1}, 3);
  std::array<Eigen::MatrixXd, 3> poles;
  for (auto& c : poles) c = Eigen::MatrixXd::NullaryExpr(v.poles, u.poles, [&] { return coordinate(rng); });
  const Handle(Geom_BSplineSurface) surface = detail::makeOccSurface(u, v, poles);
  EXPECT_TRUE(surface->IsUPeriodic());
  EXPECT_FALSE(surface->IsVPeriodic());
  const std::vector<double> us = samples(13, false), vs = samples(9, true);
  const Eigen::MatrixXd bu = u.matrix(us), bv = v.matrix(vs);
  for (int c = 0; c < 3; ++c) {
    const Eigen::MatrixXd mine = bv * poles[c] * bu.transpose();  // rows v, columns u
    for (std::size_t j = 0; j < vs.size(); ++j)
      for (std::size_t i = 0; i < us.size(); ++i)
        EXPECT_NEAR(surface->Value(us[i], vs[j]).Coord(c + 1), mine(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)), 1e-12);
  }
}

}  // namespace
}  // namespace bodymodel
