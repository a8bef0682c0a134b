#include "correction_steps.hpp"

#include <Geom_BSplineCurve.hxx>
#include <algorithm>
#include <cmath>

namespace bodymodel::detail {

std::vector<double> correctionStations(double L, double step) {
  const int n = static_cast<int>(std::ceil(L / step - 1e-9)) + 1;
  std::vector<double> xs;
  for (int i = 0; i < n; ++i) xs.push_back(std::min(L, i * step));
  return xs;
}

bool onBridge(const std::vector<Eigen::Vector2d>& outline, double x, double z, double maxLength) {
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[(i + 1) % n];
    if ((a.x() - x) * (b.x() - x) > 0.0 || a.x() == b.x() || (b - a).norm() <= maxLength) continue;
    if (std::abs(a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()) - z) < 1e-9) return true;
  }
  return false;
}

void interpolateFlagged(std::vector<double>& values, const std::vector<bool>& flagged) {
  const std::size_t n = values.size();
  std::size_t previous = n;  // the last unflagged index seen (n: none yet)
  for (std::size_t i = 0; i <= n; ++i) {
    if (i < n && flagged[i]) continue;
    const std::size_t from = previous == n ? 0 : previous + 1;
    for (std::size_t k = from; k < i; ++k) {
      if (previous == n && i == n) return;  // nothing measured
      if (previous == n) values[k] = values[i];
      else if (i == n) values[k] = values[previous];
      else values[k] = values[previous] + (values[i] - values[previous]) * double(k - previous) / double(i - previous);
    }
    previous = i;
  }
}

EdgeDifferences measureEdgeDifferences(const std::vector<Eigen::Vector2d>& model, const std::vector<Eigen::Vector2d>& photo,
                                       const std::vector<double>& stations, double first, double last, double step,
                                       double tolerance, double maxBridgeMm) {
  std::vector<double> span;
  for (double x : stations)
    if (x >= first && x <= last) span.push_back(x);
  const LateralEdges seen = edgesAt(photo, span);
  const LateralEdges mine = edgesAt(model, seen.x);
  EdgeDifferences out;
  std::vector<bool> upperBridged, lowerBridged;
  for (std::size_t k = 0, j = 0; k < seen.x.size(); ++k) {
    while (j < mine.x.size() && mine.x[j] < seen.x[k]) ++j;
    if (j == mine.x.size() || mine.x[j] != seen.x[k]) continue;
    out.stations.push_back(static_cast<std::size_t>(std::lround(seen.x[k] / step)));
    out.upper.push_back(seen.dorsalZ[k] - mine.dorsalZ[j]);
    out.lower.push_back(seen.ventralZ[k] - mine.ventralZ[j]);
    upperBridged.push_back(onBridge(photo, seen.x[k], seen.dorsalZ[k], maxBridgeMm));
    lowerBridged.push_back(onBridge(photo, seen.x[k], seen.ventralZ[k], maxBridgeMm));
  }
  out.bridgedUpper = static_cast<int>(std::count(upperBridged.begin(), upperBridged.end(), true));
  out.bridgedLower = static_cast<int>(std::count(lowerBridged.begin(), lowerBridged.end(), true));
  interpolateFlagged(out.upper, upperBridged);
  interpolateFlagged(out.lower, lowerBridged);
  // A gap in the measured stations (the outline misses them) would make the spline's steps
  // uneven: the smoothing runs over the measured values in order, which is what they are.
  out.smoothUpper = smoothWithin(out.upper, tolerance);
  out.smoothLower = smoothWithin(out.lower, tolerance);
  return out;
}

double tailSlope(const std::vector<double>& xs, const std::vector<double>& values, const std::vector<bool>& measured, std::size_t i0,
                 std::size_t i1, double from) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
  for (std::size_t i = i0; i <= i1; ++i) {
    if (!measured[i] || xs[i] < from) continue;
    sx += xs[i], sy += values[i], sxx += xs[i] * xs[i], sxy += xs[i] * values[i], ++cnt;
  }
  const double det = cnt * sxx - sx * sx;
  return cnt > 2 && det > 0 ? (cnt * sxy - sx * sy) / det : 0.0;
}

double Placement::toleranceAt(double x, double base) const { return std::hypot(base, offsetMm + tilt * std::abs(x - centreMm)); }

Placement placementUncertainty(const std::vector<double>& anchorXs, const CorrectionOptions& o) {
  Placement out;
  if (anchorXs.size() < 3) return out;
  const double sigma = o.curveToleranceMm / std::sqrt(3.0);
  for (double x : anchorXs) out.centreMm += x;
  out.centreMm /= static_cast<double>(anchorXs.size());
  double sxx = 0.0;
  for (double x : anchorXs) sxx += (x - out.centreMm) * (x - out.centreMm);
  out.tilt = o.gaugeSigmas * sigma / std::sqrt(sxx);
  out.offsetMm = o.gaugeSigmas * sigma / std::sqrt(static_cast<double>(anchorXs.size()));
  return out;
}

Placement headPlacement(std::initializer_list<const FairedCurve*> rails, double L, const CorrectionOptions& o) {
  std::vector<double> anchor;
  for (const FairedCurve* rail : rails)
    for (const DigitizedPoint& p : rail->points)
      if (p.position.x() >= o.anchorStartFraction * L && p.position.x() <= o.anchorEndFraction * L) anchor.push_back(p.position.x());
  return placementUncertainty(anchor, o);
}

void moveCurves(CurveSet& curves, const std::function<Point3(const Point3&)>& map) {
  auto move = [&](FairedCurve& c) {
    for (DigitizedPoint& p : c.points) p.position = map(p.position);
    if (!c.curve.IsNull()) {
      Handle(Geom_BSplineCurve) copy = Handle(Geom_BSplineCurve)::DownCast(c.curve->Copy());  // the set's copies share it
      for (int i = 1; i <= copy->NbPoles(); ++i) {
        const gp_Pnt q = copy->Pole(i);
        const Point3 moved = map({q.X(), q.Y(), q.Z()});
        copy->SetPole(i, gp_Pnt(moved.x(), moved.y(), moved.z()));
      }
      c.curve = copy;
    }
  };
  move(curves.dorsalRail);
  move(curves.ventralRail);
  for (FairedCurve& s : curves.sections) {
    move(s);
    s.dorsal.point = map(s.dorsal.point);
    s.ventral.point = map(s.ventral.point);
  }
  const Point3 snout(0.0, 0.0, 0.0), tail(curves.bodyLengthMm, 0.0, 0.0);
  curves.snoutTipShift = map(snout + curves.snoutTipShift) - snout;
  curves.tailTipShift = map(tail + curves.tailTipShift) - tail;
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace bodymodel::detail
