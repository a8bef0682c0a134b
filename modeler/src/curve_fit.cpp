#include "bodymodel/curve_fit.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <Eigen/Dense>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/error.hpp"
#include "occ_geometry.hpp"

namespace bodymodel {
namespace {

// Chord-length parameters in [0,1]; a closed curve's last chord (back to the first point) counts.
std::vector<double> chordParameters(const std::vector<Point3>& pts, bool closed) {
  std::vector<double> t = cumulativeLengths(pts, closed);
  const double total = t.back();
  if (total <= 0.0) throwGeometryError("curve points are all at one place");
  t.resize(pts.size());
  for (double& v : t) v /= total;
  if (!closed) t.back() = 1.0;
  return t;
}

// Roughness penalty: squared second differences of the control polygon (wrapping when periodic).
Eigen::MatrixXd roughnessPenalty(const BSplineBasis& basis) {
  const int n = basis.poles;
  Eigen::MatrixXd penalty = Eigen::MatrixXd::Zero(n, n);
  const int firstRow = basis.periodic ? 0 : 1, lastRow = basis.periodic ? n : n - 1;
  for (int i = firstRow; i < lastRow; ++i) {
    const int idx[3] = {basis.pole(i - 1), i, basis.pole(i + 1)};
    const double w[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) penalty(idx[a], idx[b]) += w[a] * w[b];
  }
  return penalty;
}

// The points with their weights, and their non-zero basis values at the current parameters.
struct Samples {
  Eigen::MatrixX3d data;
  std::vector<double> weights;
  std::vector<int> first;  // function of the first non-zero value
  std::vector<std::array<double, kMaxBSplineDegree + 1>> values;

  Samples(const std::vector<Point3>& points, const std::vector<double>& w)
      : data(static_cast<Eigen::Index>(points.size()), 3), weights(w.empty() ? std::vector<double>(points.size(), 1.0) : w),
        first(points.size()), values(points.size()) {
    for (std::size_t i = 0; i < points.size(); ++i) data.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  int size() const { return static_cast<int>(first.size()); }
  void evaluate(const BSplineBasis& basis, const std::vector<double>& parameters) {
    for (std::size_t i = 0; i < first.size(); ++i) {
      double t = parameters[i];
      if (basis.periodic) t = wrapPeriodic(t);
      first[i] = basis.nonZero(t, values[i].data());
    }
  }
  // The curve with control points c at sample i.
  Eigen::RowVector3d curveAt(const BSplineBasis& basis, const Eigen::MatrixX3d& c, int i) const {
    Eigen::RowVector3d q = Eigen::RowVector3d::Zero();
    for (int a = 0; a <= basis.degree; ++a) q += values[i][a] * c.row(basis.pole(first[i] + a));
    return q;
  }
};

// Normal equations of the weighted least-squares fit, BᵀWB c = BᵀW d.
struct NormalEquations {
  Eigen::MatrixXd normal;
  Eigen::MatrixX3d rhs;
};

NormalEquations normalEquations(const BSplineBasis& basis, const Samples& s) {
  const int n = basis.poles, p = basis.degree;
  NormalEquations e{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixX3d::Zero(n, 3)};
  for (int i = 0; i < s.size(); ++i) {
    const double wi = s.weights[i];
    for (int a = 0; a <= p; ++a) {
      const int ia = basis.pole(s.first[i] + a);
      e.rhs.row(ia) += wi * s.values[i][a] * s.data.row(i);
      for (int b = 0; b <= p; ++b) e.normal(ia, basis.pole(s.first[i] + b)) += wi * s.values[i][a] * s.values[i][b];
    }
  }
  return e;
}

struct Solved {
  Eigen::MatrixX3d poles;
  double gcv = std::numeric_limits<double>::infinity();
  double smoothing = 0.0;  // penalty weight relative to the data's scale
};

// The penalty weight 10^-8 … 10^2 (in half decades, relative to the data's scale) with the
// smallest generalized cross-validation score.
Solved smoothestByCrossValidation(const BSplineBasis& basis, const NormalEquations& e, const Eigen::MatrixXd& penalty,
                                  const Samples& s) {
  const int m = s.size();
  const double scale = e.normal.trace() / std::max(penalty.trace(), 1e-300);
  Solved best;
  for (double logLambda = -8.0; logLambda <= 2.0; logLambda += 0.5) {
    const double lambda = scale * std::pow(10.0, logLambda);
    Eigen::LDLT<Eigen::MatrixXd> solver(e.normal + lambda * penalty);
    if (solver.info() != Eigen::Success) continue;
    Eigen::MatrixX3d c = solver.solve(e.rhs);
    const double traceHat = solver.solve(e.normal).trace();
    double rss = 0.0;
    for (int i = 0; i < m; ++i) rss += s.weights[i] * (s.curveAt(basis, c, i) - s.data.row(i)).squaredNorm();
    const double dof = std::max(m - traceHat, 0.5);
    const double gcv = m * rss / (dof * dof);
    if (gcv < best.gcv) best = {c, gcv, lambda / scale};
  }
  if (!std::isfinite(best.gcv)) throwGeometryError("the curve fit is singular");
  return best;
}

// Distances of the points to the fitted curve at their parameters, RMS, max and worst.
void measureDistances(CurveFit& result, const std::vector<Point3>& points) {
  const std::size_t m = points.size();
  result.distances.resize(m);
  double sum = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double d = (detail::toPoint(result.curve->Value(result.parameters[i])) - points[i]).norm();
    result.distances[i] = d;
    sum += d * d;
    if (d > result.max) {
      result.max = d;
      result.worst = i;
    }
  }
  result.rms = std::sqrt(sum / static_cast<double>(m));
}

// Control points: controlPointsPerPoint × points, within the options' bounds and at most one a point.
int controlPointCount(int points, const CurveFitOptions& o) {
  const int n = std::clamp(static_cast<int>(std::lround(o.controlPointsPerPoint * points)), o.minControlPoints, o.maxControlPoints);
  return std::min(n, std::max(points, o.degree + 2));
}

CurveFit fit(const std::vector<Point3>& points, bool closed, const CurveFitOptions& o, const std::vector<double>& weights) {
  const int m = static_cast<int>(points.size());
  if (!weights.empty() && weights.size() != points.size()) throwGeometryError("one weight per point expected");
  if (m < 4) throwGeometryError("a curve needs at least 4 points to be faired, found " + std::to_string(m));
  if (o.degree < 1 || o.degree > kMaxBSplineDegree)
    throwInputError({}, "curve fit: the degree must be 1 to " + std::to_string(kMaxBSplineDegree) + ", got " + std::to_string(o.degree));
  const int n = controlPointCount(m, o);
  const BSplineBasis basis = closed ? BSplineBasis::uniformPeriodic(n, o.degree) : BSplineBasis::uniformClamped(n, o.degree);
  const Eigen::MatrixXd penalty = roughnessPenalty(basis);
  Samples samples(points, weights);
  CurveFit result;
  result.parameters = chordParameters(points, closed);
  for (int pass = 0; pass <= o.parameterCorrectionPasses; ++pass) {
    samples.evaluate(basis, result.parameters);
    const Solved best = smoothestByCrossValidation(basis, normalEquations(basis, samples), penalty, samples);
    result.smoothing = best.smoothing;
    result.curve = detail::makeOccCurve(basis, best.poles);
    for (int i = 0; i < m; ++i) result.parameters[i] = closestParameter(*result.curve, points[i], result.parameters[i]);
  }
  measureDistances(result, points);
  return result;
}

}  // namespace

double closestParameter(const Geom_BSplineCurve& curve, const Point3& point, double guess) {
  const bool periodic = curve.IsPeriodic();
  const double lo = curve.FirstParameter(), hi = curve.LastParameter();
  double t = guess;
  for (int iter = 0; iter < 12; ++iter) {
    gp_Pnt c;
    gp_Vec d1, d2;
    curve.D2(t, c, d1, d2);
    const gp_Vec r(gp_Pnt(point.x(), point.y(), point.z()), c);
    const double g = r.Dot(d1);
    const double dg = d1.Dot(d1) + r.Dot(d2);
    if (dg <= 1e-300) break;
    double step = -g / dg;
    const double maxStep = 0.05 * (hi - lo);  // stay near the guess: closest *local* point
    step = std::clamp(step, -maxStep, maxStep);
    t += step;
    if (!periodic) t = std::clamp(t, lo, hi);
    if (std::abs(step) < 1e-12) break;
  }
  return t;
}

CurveFit fitOpenCurve(const std::vector<Point3>& points, const CurveFitOptions& options, const std::vector<double>& weights) {
  return fit(points, false, options, weights);
}

CurveFit fitClosedCurve(const std::vector<Point3>& points, const CurveFitOptions& options, const std::vector<double>& weights) {
  return fit(points, true, options, weights);
}

}  // namespace bodymodel
