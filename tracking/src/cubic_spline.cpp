// Not-a-knot cubic spline in slope form, the equations and piece coefficients of scipy's
// CubicSpline, so that both agree to rounding.
#include "bodymodel/tracking/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {
namespace {

// Solves the tridiagonal system (sub, diag, super) x = rhs for every column of rhs by Gaussian
// elimination with partial pivoting (LAPACK dgtsv, which scipy's banded solver also pivots like);
// the not-a-knot rows are not diagonally dominant. `sub[i]` is row i+1's entry left of the
// diagonal, `super[i]` row i's entry right of it.
Eigen::MatrixXd solveTridiagonal(std::vector<double> sub, std::vector<double> diag, std::vector<double> super,
                                 Eigen::MatrixXd rhs) {
  const std::size_t n = diag.size();
  std::vector<double> super2(n, 0.0);  // fill-in of row interchanges, two right of the diagonal
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    if (std::abs(diag[i]) >= std::abs(sub[i])) {
      const double factor = sub[i] / diag[i];
      diag[i + 1] -= factor * super[i];
      rhs.row(r + 1) -= factor * rhs.row(r);
    } else {
      const double factor = diag[i] / sub[i];
      diag[i] = sub[i];
      const double below = diag[i + 1];
      diag[i + 1] = super[i] - factor * below;
      if (i + 2 < n) {
        super2[i] = super[i + 1];
        super[i + 1] = -factor * super2[i];
      }
      super[i] = below;
      rhs.row(r).swap(rhs.row(r + 1));  // row r now holds the old row r+1
      rhs.row(r + 1) -= factor * rhs.row(r);
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    const auto r = static_cast<Eigen::Index>(k);
    if (k + 1 < n) rhs.row(r) -= super[k] * rhs.row(r + 1);
    if (k + 2 < n) rhs.row(r) -= super2[k] * rhs.row(r + 2);
    rhs.row(r) /= diag[k];
  }
  return rhs;
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> knots, Eigen::MatrixXd values)
    : knots_(std::move(knots)), values_(std::move(values)) {
  const std::size_t n = knots_.size();
  if (n < 2) throwInputError(SourceLocation{}, "a cubic spline needs at least 2 knots, got " + std::to_string(n));
  if (static_cast<std::size_t>(values_.rows()) != n)
    throwInputError(SourceLocation{}, "a cubic spline needs one row of values per knot: " + std::to_string(n) +
                                          " knots, " + std::to_string(values_.rows()) + " rows");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(knots_[i]) || (i > 0 && !(knots_[i] > knots_[i - 1])))
      throwInputError(SourceLocation{}, "cubic spline knots must be finite and strictly increasing (knot " +
                                            std::to_string(i + 1) + ")");
  }
  if (!values_.allFinite()) throwInputError(SourceLocation{}, "cubic spline values must be finite");

  const auto m = values_.cols();
  std::vector<double> dx(n - 1);
  Eigen::MatrixXd slope(static_cast<Eigen::Index>(n - 1), m);  // of each piece's chord
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    dx[i] = knots_[i + 1] - knots_[i];
    slope.row(r) = (values_.row(r + 1) - values_.row(r)) / dx[i];
  }

  if (n == 2) {
    slopes_ = slope.replicate(2, 1);  // the straight line
  } else if (n == 3) {
    // The parabola through the three knots (both not-a-knot conditions at once).
    Eigen::Matrix3d a;
    a << 1, 1, 0, dx[1], 2 * (dx[0] + dx[1]), dx[0], 0, 1, 1;
    Eigen::MatrixXd b(3, m);
    b.row(0) = 2 * slope.row(0);
    b.row(1) = 3 * (dx[0] * slope.row(1) + dx[1] * slope.row(0));
    b.row(2) = 2 * slope.row(1);
    slopes_ = a.partialPivLu().solve(b);
  } else {
    // Continuity of the second derivative at the inner knots, not-a-knot at the ends.
    std::vector<double> sub(n - 1), diag(n), super(n - 1);
    Eigen::MatrixXd b(static_cast<Eigen::Index>(n), m);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      sub[i - 1] = dx[i];
      diag[i] = 2 * (dx[i - 1] + dx[i]);
      super[i] = dx[i - 1];
      b.row(r) = 3 * (dx[i] * slope.row(r - 1) + dx[i - 1] * slope.row(r));
    }
    const double dStart = knots_[2] - knots_[0];
    diag[0] = dx[1];
    super[0] = dStart;
    b.row(0) = ((dx[0] + 2 * dStart) * dx[1] * slope.row(0) + dx[0] * dx[0] * slope.row(1)) / dStart;
    const double dEnd = knots_[n - 1] - knots_[n - 3];
    const auto last = static_cast<Eigen::Index>(n - 1);
    diag[n - 1] = dx[n - 3];
    sub[n - 2] = dEnd;
    b.row(last) = (dx[n - 2] * dx[n - 2] * slope.row(last - 2) + (2 * dEnd + dx[n - 2]) * dx[n - 3] * slope.row(last - 1)) / dEnd;
    slopes_ = solveTridiagonal(std::move(sub), std::move(diag), std::move(super), std::move(b));
  }
  // Knots a hair apart under different values (times 1e-300 s apart) overflow the slopes.
  if (!slopes_.allFinite())
    throwInputError(SourceLocation{}, "the cubic spline overflows: knots too close together for the change of their values");
}

Eigen::RowVectorXd CubicSpline::operator()(double x) const {
  const std::size_t n = knots_.size();
  // The piece i with knots[i] <= x < knots[i+1]; the end pieces beyond the ends.
  const auto upper = std::upper_bound(knots_.begin(), knots_.end(), x);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - knots_.begin() - 1, 0));
  if (knots_[i] == x) return values_.row(static_cast<Eigen::Index>(i));  // exactly through the keys
  i = std::min(i, n - 2);
  const auto r = static_cast<Eigen::Index>(i);
  const double h = knots_[i + 1] - knots_[i];
  const Eigen::RowVectorXd chord = (values_.row(r + 1) - values_.row(r)) / h;
  const Eigen::RowVectorXd t = (slopes_.row(r) + slopes_.row(r + 1) - 2 * chord) / h;
  const Eigen::RowVectorXd c3 = t / h;
  const Eigen::RowVectorXd c2 = (chord - slopes_.row(r)) / h - t;
  const double s = x - knots_[i];
  return values_.row(r) + slopes_.row(r) * s + c2 * (s * s) + c3 * (s * s * s);
}

Eigen::MatrixXd CubicSpline::evaluate(const std::vector<double>& xs) const {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(xs.size()), values_.cols());
  for (std::size_t k = 0; k < xs.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = (*this)(xs[k]);
  return out;
}

}  // namespace bodymodel::tracking
