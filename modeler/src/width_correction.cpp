#include "bodymodel/width_correction.hpp"

#include <Geom_BSplineCurve.hxx>
#include <algorithm>
#include <cmath>

#include "bodymodel/error.hpp"
#include "correction_steps.hpp"
#include "sweep_steps.hpp"

namespace bodymodel {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

using detail::smoothstep;

// The swept grid of the curves (the sweep's steps 1–3): the rings the surface is fitted to.
detail::SweptGrid sweptGrid(const CurveSet& curves, const SweepOptions& sweep) {
  if (curves.sections.size() < 2) throwGeometryError("the correction against the top photo needs at least 2 sections");
  const detail::RailPair rails(curves);
  const std::vector<double> stations = rails.stations();
  const detail::CompatibleSections sections = detail::sampleCompatibleSections(curves, rails, stations, sweep);
  return detail::buildSweptGrid(rails, sections, stations, sweep, curves.dorsalRail.source);
}

WidthStation lerp(const WidthStation& a, const WidthStation& b, double t, double x) {
  WidthStation c = a;
  auto mix = [t](double p, double q) { return p + t * (q - p); };
  c.xMm = x;
  c.modelRightY = mix(a.modelRightY, b.modelRightY);
  c.modelLeftY = mix(a.modelLeftY, b.modelLeftY);
  c.measuredRightMm = mix(a.measuredRightMm, b.measuredRightMm);
  c.measuredLeftMm = mix(a.measuredLeftMm, b.measuredLeftMm);
  c.rightMm = mix(a.rightMm, b.rightMm);
  c.leftMm = mix(a.leftMm, b.leftMm);
  c.midlineMm = mix(a.midlineMm, b.midlineMm);
  c.midlineOffsetMm = mix(a.midlineOffsetMm, b.midlineOffsetMm);
  c.widthScale = mix(a.widthScale, b.widthScale);
  c.leanDeg = mix(a.leanDeg, b.leanDeg);
  c.tiltDeg = mix(a.tiltDeg, b.tiltDeg);
  c.toleranceMm = mix(a.toleranceMm, b.toleranceMm);
  c.measured = a.measured && b.measured;
  c.applied = a.applied || b.applied;
  return c;
}

// The gate by lobes: a run of differences of one sign (between two zero crossings) is applied
// whole, by the share its largest significance earns (none within the tolerance, all beyond
// twice it), so that a bend or a width change significant at its peak is applied along its
// whole run, where it fades into the tolerance too, and a lobe of noise is not applied at all.
std::vector<double> lobeShares(const std::vector<double>& d, const std::vector<double>& tolerance) {
  std::vector<double> share(d.size(), 0.0);
  for (std::size_t i = 0; i < d.size();) {
    std::size_t j = i;
    double best = 0.0;
    while (j < d.size() && (d[j] > 0.0) == (d[i] > 0.0) && d[j] != 0.0) {
      const double t = tolerance[j];
      best = std::max(best, t > 0.0 ? smoothstep((std::abs(d[j]) - t) / t) : 1.0);
      ++j;
    }
    if (j == i) ++j;  // an exact zero: a lobe of its own, nothing to apply
    for (std::size_t k = i; k < j; ++k) share[k] = best;
    i = j;
  }
  return share;
}

}  // namespace

std::vector<Eigen::Vector2d> dorsalProjection(const CurveSet& curves, const SweepOptions& sweep) {
  const detail::SweptGrid g = sweptGrid(curves, sweep);
  const Eigen::Index rings = g.xyz[0].rows(), around = g.xyz[0].cols();
  std::vector<Eigen::Vector2d> right{Eigen::Vector2d(g.snout.x(), g.snout.y())}, left;
  for (Eigen::Index r = 1; r + 1 < rings; ++r) {
    Eigen::Index hi = 0, lo = 0;
    for (Eigen::Index j = 1; j < around; ++j) {
      if (g.xyz[1](r, j) > g.xyz[1](r, hi)) hi = j;
      if (g.xyz[1](r, j) < g.xyz[1](r, lo)) lo = j;
    }
    right.emplace_back(g.xyz[0](r, hi), g.xyz[1](r, hi));
    left.emplace_back(g.xyz[0](r, lo), g.xyz[1](r, lo));
  }
  right.emplace_back(g.tail.x(), g.tail.y());
  right.insert(right.end(), left.rbegin(), left.rend());
  return right;
}

std::vector<Eigen::Vector2d> withoutNarrowTail(const std::vector<Eigen::Vector2d>& projection, double minWidthMm) {
  if (projection.empty()) return projection;
  double x0 = projection.front().x(), x1 = x0;
  for (const auto& p : projection) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
  std::vector<double> xs;
  for (double x = x0 + 0.25; x < x1; x += 0.25) xs.push_back(x);
  const LateralEdges e = edgesAt(projection, xs);
  if (e.x.empty()) return projection;
  // From the widest station toward the tail: the first narrower than minWidth ends it.
  std::size_t widest = 0;
  for (std::size_t i = 0; i < e.x.size(); ++i)
    if (e.dorsalZ[i] - e.ventralZ[i] > e.dorsalZ[widest] - e.ventralZ[widest]) widest = i;
  double clip = x1;
  for (std::size_t i = widest; i < e.x.size(); ++i)
    if (e.dorsalZ[i] - e.ventralZ[i] < minWidthMm) {
      clip = e.x[i];
      break;
    }
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : projection)
    if (p.x() <= clip) out.push_back(p);
  return out;
}

WidestHeights widestPointHeights(const CurveSet& curves, const SweepOptions& sweep, double stepMm) {
  const detail::SweptGrid g = sweptGrid(curves, sweep);
  const Eigen::Index rings = g.xyz[0].rows(), around = g.xyz[0].cols();
  // Per ring: x, and the widest point's height above the ring's lowest point.
  std::vector<double> ringX, ringH;
  for (Eigen::Index r = 1; r + 1 < rings; ++r) {
    Eigen::Index widest = 0, lowest = 0;
    for (Eigen::Index j = 1; j < around; ++j) {
      if (std::abs(g.xyz[1](r, j)) > std::abs(g.xyz[1](r, widest))) widest = j;
      if (g.xyz[2](r, j) < g.xyz[2](r, lowest)) lowest = j;
    }
    ringX.push_back(g.xyz[0].row(r).mean());
    ringH.push_back(g.xyz[2](r, widest) - g.xyz[2](r, lowest));
  }
  WidestHeights out;
  if (ringX.empty()) return out;
  const double L = curves.bodyLengthMm;
  for (double x = 0.0; x <= L + 1e-9; x += stepMm) {
    const auto it = std::lower_bound(ringX.begin(), ringX.end(), x);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - ringX.begin()), ringX.size() - 1);
    out.xMm.push_back(x);
    out.heightMm.push_back(std::max(0.0, ringH[i]));
  }
  return out;
}

WidthStation WidthCorrection::at(double x) const {
  return detail::stationAt(profile, stepMm, x, lerp);
}

Point3 WidthCorrection::apply(const Point3& p) const {
  if (!any()) return p;
  // The foot of p on the model's midline: d = p − M(s) has no part along the midline's tangent.
  double s = p.x();
  double along = 0.0, across = 0.0;
  WidthStation c;
  for (int it = 0; it < 8; ++it) {
    c = at(s);
    const double b = c.leanDeg / kRadToDeg;
    const double dx = p.x() - s, dy = p.y() - c.midlineMm;
    along = dx * std::cos(b) + dy * std::sin(b);
    across = -dx * std::sin(b) + dy * std::cos(b);
    if (std::abs(along) < 1e-9) break;
    s += along * std::cos(b);
  }
  // The same coordinates about the corrected midline, the width scaled.
  const double b = (c.leanDeg + c.tiltDeg) / kRadToDeg;
  const double eta = c.widthScale * across;
  return {s + along * std::cos(b) - eta * std::sin(b), c.midlineMm + c.midlineOffsetMm + along * std::sin(b) + eta * std::cos(b),
          p.z()};
}

namespace {

// Step 1: the profile's stations with the model's top-view edges at each (at the tips the
// poles: both edges meet there).
std::vector<WidthStation> topProfile(const std::vector<Eigen::Vector2d>& model, const std::vector<double>& xs) {
  std::vector<WidthStation> profile(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) profile[i].xMm = xs[i];
  const LateralEdges e = edgesAt(model, xs);
  std::size_t k = 0;
  for (std::size_t i = 0; i < xs.size() && !e.x.empty(); ++i) {
    while (k + 1 < e.x.size() && e.x[k] < xs[i]) ++k;
    profile[i].modelRightY = e.dorsalZ[k];
    profile[i].modelLeftY = e.ventralZ[k];
  }
  const Eigen::Vector2d& snout = model.front();
  const auto tail = std::max_element(model.begin(), model.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  profile.front().modelRightY = profile.front().modelLeftY = snout.y();
  profile.back().modelRightY = profile.back().modelLeftY = tail->y();
  return profile;
}

// What the edges say, as the midline's move m = (Δr + Δl)/2 (a bend) and the half-width's
// change w = (Δr − Δl)/2: each is gated on its own, so that the two edges' gates, opening at
// different stations, do not make a bend out of a width change.
struct TopDifferences {
  std::vector<double> bend, halfWidth;
  std::size_t i0 = 0, i1 = 0;  // the measured span
  double tailSlope = 0.0;      // the bend's line past it
};

// Step 2: the photo's edges against the model's, then the bend held at the snout end and
// continued along the line through the last 5 % of the body at the tail end (a bend grows
// toward the tail tip); the width scale is held from the nearest measured station (step 4).
TopDifferences measureTop(WidthCorrection& out, const std::vector<double>& xs, const std::vector<Eigen::Vector2d>& model,
                          const std::vector<Eigen::Vector2d>& photoOutline, double L, double measureToMm, const CorrectionOptions& o) {
  const detail::EdgeDifferences d =
      detail::measureEdgeDifferences(model, photoOutline, xs, o.endMarginFraction * L,
                                     std::min((1.0 - o.endMarginFraction) * L, measureToMm), o.stepMm, o.photoToleranceMm,
                                     o.maxBridgeMm);
  if (d.stations.size() < 10) throwGeometryError("the top photo's outline does not cover the model's body: no correction measured");
  TopDifferences t;
  t.bend.assign(out.profile.size(), 0.0);
  t.halfWidth.assign(out.profile.size(), 0.0);
  std::vector<bool> measured(out.profile.size(), false);
  for (std::size_t k = 0; k < d.stations.size(); ++k) {
    const std::size_t i = d.stations[k];
    WidthStation& s = out.profile[i];
    s.measured = measured[i] = true;
    s.measuredRightMm = d.upper[k];
    s.measuredLeftMm = d.lower[k];
    t.bend[i] = 0.5 * (d.smoothUpper[k] + d.smoothLower[k]);
    t.halfWidth[i] = 0.5 * (d.smoothUpper[k] - d.smoothLower[k]);
  }
  t.i0 = d.stations.front(), t.i1 = d.stations.back();
  for (std::size_t i = 0; i < t.i0; ++i) t.bend[i] = t.bend[t.i0];
  t.tailSlope = detail::tailSlope(xs, t.bend, measured, t.i0, t.i1, out.profile[t.i1].xMm - 0.05 * L);
  for (std::size_t i = t.i1 + 1; i < out.profile.size(); ++i) t.bend[i] = t.bend[t.i1] + t.tailSlope * (out.profile[i].xMm - out.profile[t.i1].xMm);
  return t;
}

// Step 4: the bend and the width change as applied (gated by lobes), the width scale about the
// model's smoothed midline, held past the measured span (the tips are too narrow to measure it),
// and the midline's move that, with the scale about it, takes both edges to the photo's.
void applyGates(WidthCorrection& out, const TopDifferences& t, const std::vector<double>& share, const std::vector<double>& widthShare,
                const std::vector<double>& centres) {
  for (std::size_t i = 0; i < out.profile.size(); ++i) {
    WidthStation& s = out.profile[i];
    const double m = t.bend[i] * share[i];
    const double w = t.halfWidth[i] * widthShare[i];
    s.midlineMm = centres[i];
    const double width = s.modelRightY - s.modelLeftY;
    s.widthScale = width > 1e-6 ? 1.0 + 2.0 * w / width : 1.0;
    s.rightMm = m + w;
    s.leftMm = m - w;
  }
  for (std::size_t i = 0; i < out.profile.size(); ++i) {
    WidthStation& s = out.profile[i];
    if (i >= t.i0 && i <= t.i1) continue;
    s.widthScale = out.profile[i < t.i0 ? t.i0 : t.i1].widthScale;
    const double w = 0.5 * (s.widthScale - 1.0) * (s.modelRightY - s.modelLeftY), m = 0.5 * (s.rightMm + s.leftMm);
    s.rightMm = m + w;
    s.leftMm = m - w;
  }
  for (WidthStation& s : out.profile) {
    s.applied = s.rightMm != 0.0 || s.leftMm != 0.0;
    s.midlineOffsetMm = s.applied ? s.modelRightY + s.rightMm - s.midlineMm - s.widthScale * (s.modelRightY - s.midlineMm) : 0.0;
    out.maxMoveMm = std::max({out.maxMoveMm, std::abs(s.rightMm), std::abs(s.leftMm)});
  }
}

// Step 5: the lean of the model's midline and the turn back: by the bend's slope (smoothed,
// before the gate) times the gate's share, so that the gate's opening does not steepen it.
// Slopes over ±2 mm; past the measured span both are held (the midline runs into the tips there).
void leanAndTurn(WidthCorrection& out, const TopDifferences& t, const std::vector<double>& share, const std::vector<double>& centres) {
  const std::size_t reach = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(2.0 / out.stepMm)));
  for (std::size_t i = t.i0; i <= t.i1; ++i) {
    const std::size_t a = i >= t.i0 + reach ? i - reach : t.i0, b = std::min(i + reach, t.i1);
    const double dx = out.profile[b].xMm - out.profile[a].xMm;
    if (!(dx > 0.0)) continue;
    const double lean = (centres[b] - centres[a]) / dx;
    const double bendSlope = share[i] * (t.bend[b] - t.bend[a]) / dx;
    WidthStation& s = out.profile[i];
    s.leanDeg = std::atan(lean) * kRadToDeg;
    s.tiltDeg = bendSlope == 0.0 ? 0.0 : (std::atan(lean + bendSlope) - std::atan(lean)) * kRadToDeg;
  }
  for (std::size_t i = 0; i < out.profile.size(); ++i) {
    if (i >= t.i0 && i <= t.i1) continue;
    const WidthStation& held = out.profile[i < t.i0 ? t.i0 : t.i1];
    out.profile[i].leanDeg = held.leanDeg;
    out.profile[i].tiltDeg = i < t.i0 ? held.tiltDeg : (std::atan(std::tan(held.leanDeg / kRadToDeg) + share[i] * t.tailSlope) -
                                                        held.leanDeg / kRadToDeg) * kRadToDeg;
  }
  for (const WidthStation& s : out.profile) out.maxTiltDeg = std::max(out.maxTiltDeg, std::abs(s.tiltDeg));
}

}  // namespace

WidthCorrection computeWidthCorrection(const CurveSet& curves, const std::vector<Eigen::Vector2d>& photoOutline,
                                       const CorrectionOptions& options, const SweepOptions& sweep, double measureToMm) {
  const double L = curves.bodyLengthMm;
  if (!(L > 0.0) || !(options.stepMm > 0.0)) throwGeometryError("the correction needs a body length and a positive step");
  WidthCorrection out;
  out.photoToleranceMm = options.photoToleranceMm;
  out.toleranceMm = std::hypot(options.photoToleranceMm, options.curveToleranceMm);
  out.stepMm = options.stepMm;
  const std::vector<double> xs = detail::correctionStations(L, options.stepMm);
  const std::vector<Eigen::Vector2d> model = dorsalProjection(curves, sweep);
  out.profile = topProfile(model, xs);
  const TopDifferences t = measureTop(out, xs, model, photoOutline, L, measureToMm, options);
  // Step 3: the placement's uncertainty: the top view is held on the head, whose midline in y
  // both rails carry.
  const detail::Placement placement = detail::headPlacement({&curves.dorsalRail, &curves.ventralRail}, L, options);
  out.tiltUncertainty = placement.tilt;
  // The midline, smoothed (its direction is the sections' lean); the gate (lobeShares) for the
  // bend and the width each.
  std::vector<double> centres, tolerances;
  for (const WidthStation& s : out.profile) centres.push_back(0.5 * (s.modelRightY + s.modelLeftY));
  centres = smoothWithin(centres, 0.25 * options.photoToleranceMm);
  for (WidthStation& s : out.profile) tolerances.push_back(s.toleranceMm = placement.toleranceAt(s.xMm, out.toleranceMm));
  const std::vector<double> share = lobeShares(t.bend, tolerances), widthShare = lobeShares(t.halfWidth, tolerances);
  applyGates(out, t, share, widthShare, centres);
  leanAndTurn(out, t, share, centres);
  return out;
}

void applyWidthCorrection(CurveSet& curves, const WidthCorrection& correction) {
  if (!correction.any()) return;
  detail::moveCurves(curves, [&correction](const Point3& p) { return correction.apply(p); });
}

}  // namespace bodymodel
