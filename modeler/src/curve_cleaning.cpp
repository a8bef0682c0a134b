#include "bodymodel/curve_cleaning.hpp"

#include <fmt/format.h>

#include <Geom_BSplineCurve.hxx>

#include <algorithm>
#include <cmath>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/curve_fit.hpp"

namespace bodymodel {
namespace {
std::string curveLabel(const DigitizedCurve& c) { return c.name.empty() ? std::string("unnamed curve") : "'" + c.name + "'"; }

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

namespace {
double distanceToSegment(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Distance from p to a faired curve: the best of 400 samples, refined by Newton steps.
double distanceToCurve(const Geom_BSplineCurve& curve, const Point3& p) {
  const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
  double guess = t0, best = 1e300;
  for (int i = 0; i <= 400; ++i) {
    const double t = t0 + (t1 - t0) * i / 400.0;
    const gp_Pnt q = curve.Value(t);
    const double d = (Point3(q.X(), q.Y(), q.Z()) - p).squaredNorm();
    if (d < best) best = d, guess = t;
  }
  const gp_Pnt q = curve.Value(closestParameter(curve, p, guess));
  return std::min(std::sqrt(best), (Point3(q.X(), q.Y(), q.Z()) - p).norm());
}

CurveFit fitPoints(const std::vector<DigitizedPoint>& points, bool closed, std::size_t leaveOut) {
  std::vector<Point3> positions;
  positions.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (i != leaveOut) positions.push_back(points[i].position);
  return closed ? fitClosedCurve(positions) : fitOpenCurve(positions);
}
}  // namespace

std::vector<RemovedSlip> removeStylusSlips(DigitizedCurve& curve, const SlipOptions& o, bool closed, Warnings& warnings) {
  auto& pts = curve.points;
  std::vector<RemovedSlip> slips;
  constexpr std::size_t kCandidates = 3;  // leave-one-out fits per round, largest residuals first
  const double candidateMm = std::min(o.slipDistanceMm, 4.0 * o.digitizerMm);
  // At most one point in four: more than that is a curve, not slips.
  for (std::size_t removed = 0; pts.size() >= 6 && removed < pts.size() / 4;) {
    const std::size_t n = pts.size();
    // A candidate stands out from the fair curve through all points or from the chord of its
    // two neighbours (a fit may follow a lone slip part of the way).
    const CurveFit all = fitPoints(pts, closed, n);
    std::vector<double> score(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      score[i] = all.distances[i];
      if (closed || (i > 0 && i + 1 < n))
        score[i] = std::max(score[i], distanceToSegment(pts[i].position, pts[(i + n - 1) % n].position, pts[(i + 1) % n].position));
    }
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
    // Of the candidates, the one farthest from the curve through the others is the slip: a
    // slip's neighbour can stand off the curve through its other points, slip included.
    std::size_t slip = n;
    double worst = o.slipDistanceMm;
    for (std::size_t k = 0, tried = 0; k < n && tried < kCandidates && score[order[k]] > candidateMm; ++k) {
      const std::size_t i = order[k];
      if (!closed && (i == 0 || i + 1 == n)) continue;
      if (o.keep && o.keep(pts[i].position)) continue;
      ++tried;
      const double off = distanceToCurve(*fitPoints(pts, closed, i).curve, pts[i].position);
      if (off > worst) worst = off, slip = i;
    }
    if (slip == n) break;
    warnings.push_back({pts[slip].source, fmt::format("stylus slip in {} removed: point lies {:.2f} mm off the curve through the "
                                                      "other points", curveLabel(curve), worst)});
    slips.push_back({pts[slip], worst});
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(slip));
    ++removed;
  }
  return slips;
}

double polylineLength(const std::vector<DigitizedPoint>& points, bool closed) {
  std::vector<Point3> positions;
  positions.reserve(points.size());
  for (const DigitizedPoint& p : points) positions.push_back(p.position);
  if (positions.empty()) return 0.0;
  return cumulativeLengths(positions, closed && positions.size() > 2).back();
}

}  // namespace bodymodel
