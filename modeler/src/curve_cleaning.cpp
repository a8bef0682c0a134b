#include "bodymodel/curve_cleaning.hpp"

#include <fmt/format.h>

#include "bodymodel/arc_length.hpp"

namespace bodymodel {
namespace {
// A slip goes out and comes back: its point stands off the chord of its neighbours by more than
// this many chord lengths (an angle under ~37 degrees). A sharp keel traced every 2 mm stands
// off by about one chord length and is kept.
constexpr double kSpikeRatio = 1.5;

std::string curveLabel(const DigitizedCurve& c) { return c.name.empty() ? std::string("unnamed curve") : "'" + c.name + "'"; }

double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
}  // namespace

void removeDuplicatePoints(DigitizedCurve& curve, double minDistanceMm, bool closed, Warnings& warnings) {
  std::vector<DigitizedPoint> kept;
  kept.reserve(curve.points.size());
  for (const DigitizedPoint& p : curve.points) {
    if (!kept.empty() && (p.position - kept.back().position).norm() < minDistanceMm) {
      warnings.push_back({p.source, fmt::format("duplicate point in {} removed (repeats line {})",
                                                curveLabel(curve), kept.back().source.line)});
      continue;
    }
    kept.push_back(p);
  }
  if (closed && kept.size() > 2 && (kept.back().position - kept.front().position).norm() < minDistanceMm) {
    warnings.push_back({kept.back().source, fmt::format("last point of {} repeats its first point; removed",
                                                        curveLabel(curve))});
    kept.pop_back();
  }
  curve.points = std::move(kept);
}

void removeStylusSlips(DigitizedCurve& curve, double slipDistanceMm, bool closed, Warnings& warnings) {
  auto& pts = curve.points;
  // Remove the worst spike first, then look again: a slip distorts its neighbours' test.
  while (pts.size() >= 5) {
    const std::size_t n = pts.size();
    double worst = 0.0;
    std::size_t worstIndex = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) continue;
      const Point3& a = pts[(i + n - 1) % n].position;
      const Point3& b = pts[(i + 1) % n].position;
      const double off = distanceToSegment(pts[i].position, a, b);
      if (off > slipDistanceMm && off > kSpikeRatio * (b - a).norm() && off > worst) {
        worst = off;
        worstIndex = i;
      }
    }
    if (worstIndex == n) break;
    warnings.push_back({pts[worstIndex].source,
                        fmt::format("stylus slip in {} removed: point lies {:.2f} mm off its neighbours",
                                    curveLabel(curve), worst)});
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(worstIndex));
  }
}

double polylineLength(const std::vector<DigitizedPoint>& points, bool closed) {
  std::vector<Point3> positions;
  positions.reserve(points.size());
  for (const DigitizedPoint& p : points) positions.push_back(p.position);
  if (positions.empty()) return 0.0;
  return cumulativeLengths(positions, closed && positions.size() > 2).back();
}

}  // namespace bodymodel
