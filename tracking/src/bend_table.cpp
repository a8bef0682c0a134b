#include "bend_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <atomic>
#include <mutex>
#include <vector>

#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::tracking {
namespace {

constexpr int kAlphaSteps = 256;  // table rows over 0 ≤ α ≤ kMaxBendFraction
constexpr int kSigmaSteps = 512;  // table columns over 0 ≤ σ ≤ 1
constexpr int kArcSamples = 2048; // u samples of the cubic when its arc length is tabulated

// 16-point Gauss–Legendre nodes and weights on [0, 1].
constexpr std::array<double, 8> kGaussX = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                           0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kGaussW = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                           0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

double speed(double w, double alpha, double u) { return std::sqrt(w * w + 9.0 * alpha * alpha * u * u * u * u); }

// w such that the cubic (w·u, α·u³) on [0, 1] has length 1 (Newton from the straight line).
double widthForUnitLength(double alpha) {
  double w = std::sqrt(std::max(1e-6, 1.0 - alpha * alpha));
  for (int iteration = 0; iteration < 50; ++iteration) {
    double length = 0.0, dLength = 0.0;
    for (std::size_t i = 0; i < kGaussX.size(); ++i)
      for (double u : {0.5 - 0.5 * kGaussX[i], 0.5 + 0.5 * kGaussX[i]}) {
        // Halves [0, ½] and [½, 1] give the quadrature room for the u⁴ term.
        for (double half : {0.0, 0.5}) {
          const double t = half + 0.5 * u, s = speed(w, alpha, t);
          length += 0.25 * kGaussW[i] * s;
          dLength += 0.25 * kGaussW[i] * w / s;
        }
      }
    const double step = (length - 1.0) / dLength;
    w -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return w;
}

// One row: the points at σ = j / kSigmaSteps.
void fillRow(double alpha, BendPoint* row) {
  if (alpha == 0.0) {
    for (int j = 0; j <= kSigmaSteps; ++j) row[j] = {static_cast<double>(j) / kSigmaSteps, 0.0, 1.0, 0.0};
    return;
  }
  const double w = widthForUnitLength(alpha);
  // Arc length s(u) by Simpson's rule per sample interval.
  std::vector<double> s(kArcSamples + 1, 0.0);
  for (int i = 1; i <= kArcSamples; ++i) {
    const double a = static_cast<double>(i - 1) / kArcSamples, b = static_cast<double>(i) / kArcSamples;
    s[static_cast<std::size_t>(i)] =
        s[static_cast<std::size_t>(i - 1)] + (b - a) / 6.0 * (speed(w, alpha, a) + 4.0 * speed(w, alpha, 0.5 * (a + b)) + speed(w, alpha, b));
  }
  const double total = s.back();  // 1 up to the quadratures' difference; σ is taken relative to it
  std::size_t i = 0;
  for (int j = 0; j <= kSigmaSteps; ++j) {
    double u = 1.0;
    if (j < kSigmaSteps) {
      const double target = total * j / kSigmaSteps;
      while (i + 1 < s.size() && s[i + 1] < target) ++i;
      const double t = (target - s[i]) / (s[i + 1] - s[i]);
      u = (static_cast<double>(i) + t) / kArcSamples;
    }
    const double dx = w, dy = 3.0 * alpha * u * u, norm = std::hypot(dx, dy);
    row[j] = {w * u, alpha * u * u * u, dx / norm, dy / norm};
  }
}

// Rows are filled when first asked for, so that one pose does not pay
// for the whole table; after that a row costs one atomic load.
class BendTable {
 public:
  BendTable() : points_(static_cast<std::size_t>(kAlphaSteps + 1) * (kSigmaSteps + 1)), filled_(kAlphaSteps + 1) {}
  const BendPoint* row(int a) {
    BendPoint* start = points_.data() + static_cast<std::size_t>(a) * (kSigmaSteps + 1);
    std::atomic<bool>& filled = filled_[static_cast<std::size_t>(a)];
    if (!filled.load(std::memory_order_acquire)) {
      const std::lock_guard lock(mutex_);
      if (!filled.load(std::memory_order_relaxed)) {
        fillRow(kMaxBendFraction * a / kAlphaSteps, start);
        filled.store(true, std::memory_order_release);
      }
    }
    return start;
  }

 private:
  std::vector<BendPoint> points_;  // (kAlphaSteps + 1) rows of (kSigmaSteps + 1)
  std::vector<std::atomic<bool>> filled_;
  std::mutex mutex_;
};

BendTable& table() {
  static BendTable t;
  return t;
}

BendPoint mix(const BendPoint& a, const BendPoint& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.cos + t * (b.cos - a.cos), a.sin + t * (b.sin - a.sin)};
}

}  // namespace

BendRow bendRow(double alpha) {
  const double position = std::clamp(alpha / kMaxBendFraction, 0.0, 1.0) * kAlphaSteps;
  const int a = std::min(static_cast<int>(position), kAlphaSteps - 1);
  return {table().row(a), table().row(a + 1), position - a};
}

BendPoint BendRow::at(double sigma) const {
  const double position = std::min(sigma, 1.0) * kSigmaSteps;
  const int j = std::min(static_cast<int>(position), kSigmaSteps - 1);
  const double t = position - j;
  BendPoint p = mix(mix(lower_[j], lower_[j + 1], t), mix(upper_[j], upper_[j + 1], t), weight_);
  const double norm = std::sqrt(p.cos * p.cos + p.sin * p.sin);  // interpolated directions are a little short
  p.cos /= norm;
  p.sin /= norm;
  if (sigma > 1.0) {
    p.x += (sigma - 1.0) * p.cos;
    p.y += (sigma - 1.0) * p.sin;
  }
  return p;
}

}  // namespace bodymodel::tracking
