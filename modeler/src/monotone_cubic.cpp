#include "monotone_cubic.hpp"

#include <algorithm>

namespace bodymodel::detail {

std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double d0 = (y[k] - y[k - 1]) / h0, d1 = (y[k + 1] - y[k]) / h1;
    if (d0 * d1 <= 0.0) continue;
    const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
    m[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  return m;
}

Hermite hermiteAt(const std::vector<double>& x, double at) {
  Hermite w;
  if (x.size() < 2 || at <= x.front()) return w;
  if (at >= x.back()) {
    w.k = x.size() - 2;
    w.h00 = 0;
    w.h01 = 1;
    return w;
  }
  w.k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  w.width = x[w.k + 1] - x[w.k];
  const double t = (at - x[w.k]) / w.width, t2 = t * t, t3 = t2 * t;
  w.h00 = 2 * t3 - 3 * t2 + 1;
  w.h10 = t3 - 2 * t2 + t;
  w.h01 = -2 * t3 + 3 * t2;
  w.h11 = t3 - t2;
  return w;
}

double monotoneValue(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m, double at) {
  const Hermite w = hermiteAt(x, at);
  return blend(w, y[w.k], m[w.k], y[w.k + 1], m[w.k + 1]);
}

}  // namespace bodymodel::detail
