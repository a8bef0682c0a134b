#include "bodymodel/curve_cleaning.hpp"

#include <fmt/format.h>

#include <Geom_BSplineCurve.hxx>

#include <Eigen/Geometry>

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

// A real corner of an open curve, not a slip: the points on either side of point i run in
// directions that turn by at least the corner angle (the others alone say the curve turns
// there), and point i lies where they meet: ahead of the points before it, behind the points
// after it, and in their plane. A slip goes off at right angles to its curve in any direction,
// so it lies in that plane, on that side, only by chance; where the others run straight on, it
// is no corner. `ext` is the curve with the points that continue it beyond its ends (the other
// rail's), point i at ext[at].
bool isCorner(const std::vector<Point3>& ext, std::size_t at, double offMm, const SlipOptions& o) {
  if (at < 2 || at + 2 >= ext.size()) return false;
  const Point3 before = ext[at - 1] - ext[at - 2], after = ext[at + 2] - ext[at + 1];
  if (before.norm() < 1e-12 || after.norm() < 1e-12) return false;
  const Point3 d1 = before.normalized(), d2 = after.normalized();
  if (d1.dot(d2) > std::cos(o.cornerTurnDeg * M_PI / 180.0)) return false;
  const Point3& p = ext[at];
  if ((p - ext[at - 1]).dot(d1) <= 0.0 || (ext[at + 1] - p).dot(d2) <= 0.0) return false;
  const Point3 normal = d1.cross(d2);
  if (normal.norm() < 1e-9) return true;  // a turn back on itself: the plane is any plane
  const double outOfPlane = std::abs((p - 0.5 * (ext[at - 1] + ext[at + 1])).dot(normal.normalized()));
  return outOfPlane <= std::max(2.0 * o.digitizerMm, 0.25 * offMm);
}

struct Slip {
  std::size_t index;  // in the curve's points as they were
  double offMm;
};

// The slips of `pts`, worst first, as removeStylusSlips describes (removed from `pts`). An open
// curve's ends are never removed; `before` and `after` continue it beyond its first and last
// points, for the corner test.
std::vector<Slip> takeSlips(std::vector<DigitizedPoint>& pts, const SlipOptions& o, bool closed, const std::vector<Point3>& before,
                            const std::vector<Point3>& after) {
  std::vector<Slip> slips;
  std::vector<std::size_t> tags(pts.size());
  for (std::size_t i = 0; i < tags.size(); ++i) tags[i] = i;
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
    std::vector<Point3> ext;
    if (!closed) {
      ext.assign(before.rbegin(), before.rend());
      for (const auto& p : pts) ext.push_back(p.position);
      ext.insert(ext.end(), after.begin(), after.end());
    }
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
      if (off > worst && (closed || !isCorner(ext, before.size() + i, off, o))) worst = off, slip = i;
    }
    if (slip == n) break;
    slips.push_back({tags[slip], worst});
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(slip));
    tags.erase(tags.begin() + static_cast<std::ptrdiff_t>(slip));
    ++removed;
  }
  return slips;
}

void warnSlip(const DigitizedCurve& curve, const DigitizedPoint& p, double offMm, Warnings& warnings) {
  warnings.push_back({p.source, fmt::format("stylus slip in {} removed: point lies {:.2f} mm off the curve through the "
                                            "other points", curveLabel(curve), offMm)});
}

std::vector<RemovedSlip> removeSlips(DigitizedCurve& curve, const SlipOptions& o, bool closed, const std::vector<Point3>& before,
                                     const std::vector<Point3>& after, Warnings& warnings) {
  std::vector<DigitizedPoint> pts = curve.points;
  const std::vector<Slip> slips = takeSlips(pts, o, closed, before, after);
  std::vector<RemovedSlip> removed;
  for (const Slip& s : slips) {
    warnSlip(curve, curve.points[s.index], s.offMm, warnings);
    removed.push_back({curve.points[s.index], s.offMm});
  }
  curve.points = std::move(pts);
  return removed;
}

// The points that continue `rail` beyond its end `end` (its first or last point) along `other`:
// the other rail's points from its end nearest to it on, that end left out (it is the same
// place); none when the two do not meet there.
std::vector<Point3> continuation(const Point3& end, const DigitizedCurve& other, double meetMm) {
  std::vector<Point3> out;
  const auto& o = other.points;
  if (o.size() < 3) return out;
  const bool atFront = (o.front().position - end).norm() <= (o.back().position - end).norm();
  if (((atFront ? o.front() : o.back()).position - end).norm() > meetMm) return out;
  for (std::size_t k = 1; k < std::min<std::size_t>(o.size(), 3); ++k) out.push_back(o[atFront ? k : o.size() - 1 - k].position);
  return out;
}
}  // namespace

std::vector<RemovedSlip> removeStylusSlips(DigitizedCurve& curve, const SlipOptions& o, bool closed, Warnings& warnings) {
  return removeSlips(curve, o, closed, {}, {}, warnings);
}

void removeRailSlips(DigitizedCurve& first, DigitizedCurve& second, const SlipOptions& o, double meetMm, Warnings& warnings) {
  // Each rail is judged on its own points; only the corner test looks past its ends.
  const DigitizedCurve secondAsGiven = second;
  const std::pair<DigitizedCurve*, const DigitizedCurve*> pairs[2] = {{&first, &secondAsGiven}, {&second, &first}};
  for (const auto& [rail, other] : pairs) {
    if (rail->points.empty()) continue;
    removeSlips(*rail, o, false, continuation(rail->points.front().position, *other, meetMm),
                continuation(rail->points.back().position, *other, meetMm), warnings);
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
