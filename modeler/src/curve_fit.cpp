#include "bodymodel/curve_fit.hpp"

#include <BSplCLib.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <Eigen/Dense>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <math_Matrix.hxx>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/error.hpp"

namespace bodymodel {
namespace {

// Uniform knot layout of n control points, open (clamped to [0,1]) or periodic on [0,1).
struct KnotLayout {
  int degree = 3;
  int poles = 0;
  bool periodic = false;
  TColStd_Array1OfReal flat;  // flat knot sequence that BSplCLib evaluates on

  KnotLayout(int n, int p, bool isPeriodic) : degree(p), poles(n), periodic(isPeriodic) {
    if (periodic) {
      // Unclamped sequence t_j = (j - p)/n; basis i acts on pole i mod n.
      flat.Resize(1, n + 2 * p + 1, false);
      for (int j = 0; j < n + 2 * p + 1; ++j) flat(j + 1) = double(j - p) / n;
    } else {
      flat.Resize(1, n + p + 1, false);
      const int spans = n - p;
      for (int j = 0; j < n + p + 1; ++j) {
        const int k = std::clamp(j - p, 0, spans);
        flat(j + 1) = double(k) / spans;
      }
    }
  }

  // Non-zero basis values at t and the pole index of the first one.
  void basis(double t, int& first, double* values) const {
    math_Matrix m(1, 1, 1, degree + 1);
    int firstIndex = 0;
    BSplCLib::EvalBsplineBasis(0, degree + 1, flat, t, firstIndex, m);
    first = firstIndex - 1;  // 0-based
    for (int k = 0; k <= degree; ++k) values[k] = m(1, k + 1);
  }
  int pole(int index) const { return periodic ? ((index % poles) + poles) % poles : index; }
};

Handle(Geom_BSplineCurve) makeCurve(const KnotLayout& layout, const Eigen::MatrixX3d& c) {
  const int n = layout.poles, p = layout.degree;
  TColgp_Array1OfPnt poles(1, n);
  for (int i = 0; i < n; ++i) poles(i + 1) = gp_Pnt(c(i, 0), c(i, 1), c(i, 2));
  if (layout.periodic) {
    TColStd_Array1OfReal knots(1, n + 1);
    TColStd_Array1OfInteger mults(1, n + 1);
    for (int j = 0; j <= n; ++j) {
      knots(j + 1) = double(j) / n;
      mults(j + 1) = 1;
    }
    // OCC numbers periodic poles like our unclamped basis folded mod n (checked in tests).
    return new Geom_BSplineCurve(poles, knots, mults, p, true);
  }
  const int spans = n - p;
  TColStd_Array1OfReal knots(1, spans + 1);
  TColStd_Array1OfInteger mults(1, spans + 1);
  for (int j = 0; j <= spans; ++j) {
    knots(j + 1) = double(j) / spans;
    mults(j + 1) = (j == 0 || j == spans) ? p + 1 : 1;
  }
  return new Geom_BSplineCurve(poles, knots, mults, p, false);
}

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

struct Solved {
  Eigen::MatrixX3d poles;
  double gcv = 0.0;
};

CurveFit fit(const std::vector<Point3>& points, bool closed, const CurveFitOptions& o, const std::vector<double>& weights) {
  const int m = static_cast<int>(points.size());
  if (!weights.empty() && weights.size() != points.size()) throwGeometryError("one weight per point expected");
  auto weight = [&](int i) { return weights.empty() ? 1.0 : weights[static_cast<std::size_t>(i)]; };
  if (m < 4) throwGeometryError("a curve needs at least 4 points to be faired, found " + std::to_string(m));
  const int p = o.degree;
  int n = static_cast<int>(std::lround(o.controlPointsPerPoint * m));
  n = std::clamp(n, o.minControlPoints, o.maxControlPoints);
  n = std::min(n, std::max(m, p + 2));
  KnotLayout layout(n, p, closed);

  // Roughness penalty: squared second differences of the control polygon.
  Eigen::MatrixXd penalty = Eigen::MatrixXd::Zero(n, n);
  const int firstRow = closed ? 0 : 1, lastRow = closed ? n : n - 1;
  for (int i = firstRow; i < lastRow; ++i) {
    const int idx[3] = {layout.pole(i - 1), i, layout.pole(i + 1)};
    const double w[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) penalty(idx[a], idx[b]) += w[a] * w[b];
  }

  Eigen::MatrixX3d data(m, 3);
  for (int i = 0; i < m; ++i) data.row(i) = points[i].transpose();

  CurveFit result;
  result.parameters = chordParameters(points, closed);
  std::vector<int> first(m);
  std::vector<std::array<double, 8>> values(m);

  for (int pass = 0; pass <= o.parameterCorrectionPasses; ++pass) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(n, 3);
    for (int i = 0; i < m; ++i) {
      double t = result.parameters[i];
      if (closed) t -= std::floor(t);
      layout.basis(t, first[i], values[i].data());
      const double wi = weight(i);
      for (int a = 0; a <= p; ++a) {
        const int ia = layout.pole(first[i] + a);
        rhs.row(ia) += wi * values[i][a] * data.row(i);
        for (int b = 0; b <= p; ++b) normal(ia, layout.pole(first[i] + b)) += wi * values[i][a] * values[i][b];
      }
    }
    const double scale = normal.trace() / std::max(penalty.trace(), 1e-300);
    Solved best;
    best.gcv = std::numeric_limits<double>::infinity();
    for (double logLambda = -8.0; logLambda <= 2.0; logLambda += 0.5) {
      const double lambda = scale * std::pow(10.0, logLambda);
      Eigen::LDLT<Eigen::MatrixXd> solver(normal + lambda * penalty);
      if (solver.info() != Eigen::Success) continue;
      Eigen::MatrixX3d c = solver.solve(rhs);
      const double traceHat = solver.solve(normal).trace();
      double rss = 0.0;
      for (int i = 0; i < m; ++i) {
        Eigen::RowVector3d q = Eigen::RowVector3d::Zero();
        for (int a = 0; a <= p; ++a) q += values[i][a] * c.row(layout.pole(first[i] + a));
        rss += weight(i) * (q - data.row(i)).squaredNorm();
      }
      const double dof = std::max(m - traceHat, 0.5);
      const double gcv = m * rss / (dof * dof);
      if (gcv < best.gcv) {
        best.gcv = gcv;
        best.poles = c;
        result.smoothing = lambda / scale;
      }
    }
    if (!std::isfinite(best.gcv)) throwGeometryError("the curve fit is singular");
    result.curve = makeCurve(layout, best.poles);
    for (int i = 0; i < m; ++i)
      result.parameters[i] = closestParameter(*result.curve, points[i], result.parameters[i]);
  }

  result.distances.resize(m);
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const gp_Pnt q = result.curve->Value(result.parameters[i]);
    const double d = (Point3(q.X(), q.Y(), q.Z()) - points[i]).norm();
    result.distances[i] = d;
    sum += d * d;
    if (d > result.max) {
      result.max = d;
      result.worst = static_cast<std::size_t>(i);
    }
  }
  result.rms = std::sqrt(sum / m);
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
