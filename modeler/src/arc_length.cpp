#include "bodymodel/arc_length.hpp"

#include <algorithm>

#include "bodymodel/error.hpp"

namespace bodymodel {

std::vector<double> cumulativeLengths(const std::vector<Point3>& points, bool closed) {
  std::vector<double> s;
  s.reserve(points.size() + (closed ? 1 : 0));
  double total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) total += (points[i] - points[i - 1]).norm();
    s.push_back(total);
  }
  if (closed && !points.empty()) s.push_back(total + (points.front() - points.back()).norm());
  return s;
}

double interpolateIncreasing(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double f = (at - x[i - 1]) / std::max(x[i] - x[i - 1], 1e-300);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

Point3 pointAtArcFraction(const std::vector<Point3>& polyline, double fraction) {
  if (polyline.size() == 1) return polyline.front();
  // A walk along the segments rather than a table lookup: the two differ in the last bit, and
  // the body frame, hence every output, is computed with this one.
  double target = std::clamp(fraction, 0.0, 1.0) * cumulativeLengths(polyline).back();
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double seg = (polyline[i] - polyline[i - 1]).norm();
    if (target <= seg && seg > 0) return polyline[i - 1] + (target / seg) * (polyline[i] - polyline[i - 1]);
    target -= seg;
  }
  return polyline.back();
}

ArcLengthTable::ArcLengthTable(std::vector<double> parameters, const std::vector<Point3>& points)
    : parameters_(std::move(parameters)), lengths_(cumulativeLengths(points)) {
  if (parameters_.empty() || parameters_.size() != points.size())
    throw Error(ErrorKind::Internal, "an arc-length table needs one point per parameter, at least one");
}

}  // namespace bodymodel
