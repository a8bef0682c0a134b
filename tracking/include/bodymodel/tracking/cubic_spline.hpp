#pragma once
// Cubic-spline interpolation of several signals sampled at the same knots, with the not-a-knot
// end condition: scipy.interpolate.CubicSpline(x, y) with its default bc_type='not-a-knot'.
//  - 4 or more knots: the first two and the last two pieces are one cubic each (the third
//    derivative is continuous at the second and the second-to-last knot).
//  - 3 knots: the parabola through them (what scipy does for not-a-knot at both ends).
//  - 2 knots: the straight line.
#include <vector>

#include <Eigen/Core>

namespace bodymodel::tracking {

class CubicSpline {
 public:
  // `knots` strictly increasing and finite (at least 2); `values` has one row per knot and one
  // column per signal, all finite. Throws an Input error otherwise.
  CubicSpline(std::vector<double> knots, Eigen::MatrixXd values);

  // The signals at `x` (one entry per column). At a knot, exactly the knot's values; outside
  // [first knot, last knot] the end pieces are extended (scipy's extrapolate=True).
  Eigen::RowVectorXd operator()(double x) const;
  // One row per entry of `xs`.
  Eigen::MatrixXd evaluate(const std::vector<double>& xs) const;

  const std::vector<double>& knots() const { return knots_; }
  // The first derivative at each knot (one row per knot), the spline's unknowns.
  const Eigen::MatrixXd& slopes() const { return slopes_; }

 private:
  std::vector<double> knots_;
  Eigen::MatrixXd values_;
  Eigen::MatrixXd slopes_;
};

}  // namespace bodymodel::tracking
