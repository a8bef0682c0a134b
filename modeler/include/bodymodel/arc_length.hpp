#pragma once
// Arc length of densely sampled curves: cumulative chord-length tables and their inverse.
//
// A curve C is sampled at increasing parameters t_0 < t_1 < … < t_n; its arc length up to t_i
// is taken as the sum of the chords, s_0 = 0, s_i = s_{i−1} + |C(t_i) − C(t_{i−1})|, and both
// directions (t → s and s → t) are linear between samples. Sample densely enough for the chords
// to follow the curve: a chord of length h on curvature κ is short by about κ²h³/24.
//
// Only Eigen and the standard library: the simulator uses these tables as well.
#include <vector>

#include "bodymodel/curve.hpp"

namespace bodymodel {

// Cumulative chord lengths of a polyline: s_0 = 0, s_i = s_{i−1} + |p_i − p_{i−1}|. With
// `closed`, one more entry follows: the total including the chord from the last point back to
// the first.
std::vector<double> cumulativeLengths(const std::vector<Point3>& points, bool closed = false);

// The value at `at` of the piecewise-linear function through (x_i, y_i), x non-decreasing:
// y_0 at and before x_0, y_n at and after x_n. Where x repeats (a flat stretch of a cumulative
// table) the last sample of the repeat is used.
double interpolateIncreasing(const std::vector<double>& x, const std::vector<double>& y, double at);

// Point at a fraction [0,1] of a polyline's arc length (clamped); the polyline has at least one point.
Point3 pointAtArcFraction(const std::vector<Point3>& polyline, double fraction);

// Arc length along a curve sampled at increasing parameters.
class ArcLengthTable {
 public:
  // `parameters` increasing, `points` the curve at them; the same number, at least one.
  ArcLengthTable(std::vector<double> parameters, const std::vector<Point3>& points);

  // Samples `curve` (a callable double → Point3) at `parameters`.
  template <class Curve>
  static ArcLengthTable sampled(std::vector<double> parameters, Curve&& curve) {
    std::vector<Point3> points;
    points.reserve(parameters.size());
    for (double t : parameters) points.push_back(curve(t));
    return ArcLengthTable(std::move(parameters), points);
  }

  double length() const { return lengths_.back(); }
  // Parameter where the arc length from the first sample reaches `arcLength` (clamped to the table).
  double parameterAt(double arcLength) const { return interpolateIncreasing(lengths_, parameters_, arcLength); }
  // Arc length from the first sample to `parameter` (clamped to the table).
  double lengthAt(double parameter) const { return interpolateIncreasing(parameters_, lengths_, parameter); }

  const std::vector<double>& parameters() const { return parameters_; }
  const std::vector<double>& lengths() const { return lengths_; }

 private:
  std::vector<double> parameters_, lengths_;
};

}  // namespace bodymodel
