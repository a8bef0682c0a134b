#include "bodymodel/bspline_basis.hpp"

#include <BSplCLib.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <math_Matrix.hxx>

#include <algorithm>

#include "bodymodel/error.hpp"

namespace bodymodel {

std::vector<double> uniformBreaks(int spans) {
  std::vector<double> breaks(static_cast<std::size_t>(spans) + 1);
  for (int k = 0; k <= spans; ++k) breaks[static_cast<std::size_t>(k)] = double(k) / spans;
  return breaks;
}

std::vector<double> sortedDistinct(std::vector<double> values, double tolerance) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end(), [&](double kept, double next) { return next - kept < tolerance; }),
               values.end());
  return values;
}

std::vector<double> distinctKnots(const std::vector<double>& flat, double lo, double hi) {
  std::vector<double> out;
  for (double k : flat) {
    if (k < lo - 1e-12 || k > hi + 1e-12) continue;
    if (out.empty() || k - out.back() > 1e-12 * (hi - lo)) out.push_back(std::clamp(k, lo, hi));
  }
  return out;
}

BSplineBasis BSplineBasis::clamped(const std::vector<double>& breaks, int degree) {
  if (breaks.size() < 2 || degree < 1) throw Error(ErrorKind::Internal, "a clamped basis needs two breaks and degree >= 1");
  BSplineBasis b;
  b.degree = degree;
  b.poles = static_cast<int>(breaks.size()) - 1 + degree;
  b.breaks = breaks;
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    const int multiplicity = (k == 0 || k + 1 == breaks.size()) ? degree + 1 : 1;
    b.flatKnots.insert(b.flatKnots.end(), static_cast<std::size_t>(multiplicity), breaks[k]);
  }
  return b;
}

BSplineBasis BSplineBasis::uniformClamped(int poles, int degree) { return clamped(uniformBreaks(poles - degree), degree); }

BSplineBasis BSplineBasis::uniformPeriodic(int poles, int degree) {
  if (poles < degree + 1 || degree < 1) throw Error(ErrorKind::Internal, "a periodic basis needs more poles than its degree");
  BSplineBasis b;
  b.degree = degree;
  b.poles = poles;
  b.periodic = true;
  b.breaks = uniformBreaks(poles);
  for (int j = 0; j < poles + 2 * degree + 1; ++j) b.flatKnots.push_back(double(j - degree) / poles);
  return b;
}

int BSplineBasis::nonZero(double t, double* values) const {
  const TColStd_Array1OfReal flat(flatKnots.front(), 1, static_cast<int>(flatKnots.size()));
  math_Matrix m(1, 1, 1, degree + 1);
  int first = 0;
  BSplCLib::EvalBsplineBasis(0, degree + 1, flat, t, first, m);
  for (int k = 0; k <= degree; ++k) values[k] = m(1, k + 1);
  return first - 1;  // 0-based
}

Eigen::MatrixXd BSplineBasis::matrix(const std::vector<double>& params) const {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(params.size()), poles);
  double values[kMaxBSplineDegree + 1];
  for (std::size_t i = 0; i < params.size(); ++i) {
    const int first = nonZero(params[i], values);
    for (int a = 0; a <= degree; ++a) b(static_cast<Eigen::Index>(i), pole(first + a)) += values[a];
  }
  return b;
}

int findSpan(const std::vector<double>& flat, int count, int degree, double t) {
  if (t >= flat[static_cast<std::size_t>(count)]) return count - 1;
  if (t <= flat[static_cast<std::size_t>(degree)]) return degree;
  const auto it = std::upper_bound(flat.begin() + degree, flat.begin() + count + 1, t);
  return static_cast<int>(it - flat.begin()) - 1;
}

void basisFunctions(const std::vector<double>& flat, int degree, int span, double t, double* N, double* dN) {
  const int p = degree;
  double ndu[kMaxBSplineDegree + 1][kMaxBSplineDegree + 1];
  double left[kMaxBSplineDegree + 1], right[kMaxBSplineDegree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - flat[static_cast<std::size_t>(span + 1 - j)];
    right[j] = flat[static_cast<std::size_t>(span + j)] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int r = 0; r <= p; ++r) {
    N[r] = ndu[r][p];
    if (p == 0) {
      dN[r] = 0.0;
      continue;
    }
    double d = 0.0;
    if (r >= 1) d += ndu[r - 1][p - 1] / ndu[p][r - 1];
    if (r <= p - 1) d -= ndu[r][p - 1] / ndu[p][r];
    dN[r] = p * d;
  }
}

}  // namespace bodymodel
