#pragma once
// Monotone piecewise cubic interpolation (internal to the modeler): Hermite cubics through
// (x_k, y_k) with Fritsch–Carlson slopes, so that the curve never overshoots its data (it is
// flat at every local extremum) and is C1. Written out rather than taken from a library
// because one ring of the sweep evaluates thousands of these with the same interval and
// Hermite weights: hermiteAt once, blend per sample.
#include <cstddef>
#include <vector>

namespace bodymodel::detail {

// Fritsch–Carlson slopes at the x_k (x increasing, at least two): the weighted harmonic mean
// of the neighbouring secants, zero where they differ in sign and at both ends.
std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y);

// The interval of `at` among the x_k and its cubic Hermite weights (with `width` the interval's
// length, the tangent weights multiply width·m_k). Before x_0: the value y_0; after x_n: y_n.
struct Hermite {
  std::size_t k = 0;  // interval [x_k, x_k+1]
  double h00 = 1, h10 = 0, h01 = 0, h11 = 0, width = 1;
};
Hermite hermiteAt(const std::vector<double>& x, double at);

// The cubic of interval w.k with end values y0, y1 and slopes m0, m1 (any vector type).
template <class Vec>
Vec blend(const Hermite& w, const Vec& y0, const Vec& m0, const Vec& y1, const Vec& m1) {
  return w.h00 * y0 + (w.h10 * w.width) * m0 + w.h01 * y1 + (w.h11 * w.width) * m1;
}

// The interpolant through (x_k, y_k) with slopes m_k, at `at`.
double monotoneValue(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m, double at);

}  // namespace bodymodel::detail
