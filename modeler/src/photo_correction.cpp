#include "bodymodel/photo_correction.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Geom_BSplineCurve.hxx>
#include <algorithm>
#include <cmath>
#include <limits>

#include "bodymodel/error.hpp"
#include "correction_steps.hpp"

namespace bodymodel {
namespace {

// Samples of a faired rail in x–z, snout → tail.
std::vector<Eigen::Vector2d> railXz(const Geom_BSplineCurve& curve, int samples) {
  std::vector<Eigen::Vector2d> out;
  const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
  for (int i = 0; i <= samples; ++i) {
    const gp_Pnt p = curve.Value(t0 + (t1 - t0) * i / samples);
    out.emplace_back(p.X(), p.Z());
  }
  if (out.front().x() > out.back().x()) std::reverse(out.begin(), out.end());
  return out;
}

// The penalized fit (I + λ DᵀD) f = y, D the second differences.
std::vector<double> penalizedFit(const std::vector<double>& y, double lambda) {
  const int n = static_cast<int>(y.size());
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0);
  for (int k = 0; k + 2 < n; ++k) {
    const int idx[3] = {k, k + 1, k + 2};
    const double c[3] = {1.0, -2.0, 1.0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) t.emplace_back(idx[a], idx[b], lambda * c[a] * c[b]);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) rhs[i] = y[static_cast<std::size_t>(i)];
  const Eigen::VectorXd f = solver.solve(rhs);
  return {f.data(), f.data() + n};
}

double maxDeviation(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

CorrectionStation lerp(const CorrectionStation& a, const CorrectionStation& b, double t, double x) {
  CorrectionStation c = a;
  auto mix = [t](double p, double q) { return p + t * (q - p); };
  c.xMm = x;
  c.modelDorsalZ = mix(a.modelDorsalZ, b.modelDorsalZ);
  c.modelVentralZ = mix(a.modelVentralZ, b.modelVentralZ);
  c.measuredDorsalMm = mix(a.measuredDorsalMm, b.measuredDorsalMm);
  c.measuredVentralMm = mix(a.measuredVentralMm, b.measuredVentralMm);
  c.dorsalMm = mix(a.dorsalMm, b.dorsalMm);
  c.ventralMm = mix(a.ventralMm, b.ventralMm);
  c.midlineOffsetMm = mix(a.midlineOffsetMm, b.midlineOffsetMm);
  c.scaleAbove = mix(a.scaleAbove, b.scaleAbove);
  c.scaleBelow = mix(a.scaleBelow, b.scaleBelow);
  c.toleranceMm = mix(a.toleranceMm, b.toleranceMm);
  c.measured = a.measured && b.measured;
  c.applied = a.applied || b.applied;
  return c;
}

// The midline's move and the scales above and below it, from the edges' moves.
void summarise(CorrectionStation& s) {
  s.midlineOffsetMm = s.dorsalMm + 0.25 * (s.ventralMm - s.dorsalMm);
  const double half = 0.5 * (s.modelDorsalZ - s.modelVentralZ);
  if (half > 1e-9) {
    s.scaleAbove = 1.0 + (s.dorsalMm - s.midlineOffsetMm) / half;
    s.scaleBelow = 1.0 + (s.midlineOffsetMm - s.ventralMm) / half;
  }
  s.applied = s.dorsalMm != 0.0 || s.ventralMm != 0.0;
}

}  // namespace

std::vector<Eigen::Vector2d> lateralOutline(const CurveSet& curves, int samplesPerRail) {
  if (curves.dorsalRail.curve.IsNull() || curves.ventralRail.curve.IsNull()) throwGeometryError("the rails are not faired");
  std::vector<Eigen::Vector2d> outline = railXz(*curves.dorsalRail.curve, samplesPerRail);
  const std::vector<Eigen::Vector2d> ventral = railXz(*curves.ventralRail.curve, samplesPerRail);
  outline.insert(outline.end(), ventral.rbegin(), ventral.rend());
  return outline;
}

LateralEdges edgesAt(const std::vector<Eigen::Vector2d>& outline, const std::vector<double>& stations) {
  LateralEdges e;
  const std::size_t n = outline.size();
  for (double x : stations) {
    double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = outline[i];
      const Eigen::Vector2d& b = outline[(i + 1) % n];
      if ((a.x() - x) * (b.x() - x) > 0.0 || a.x() == b.x()) continue;
      const double z = a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
      top = std::max(top, z);
      bottom = std::min(bottom, z);
    }
    if (!(top > bottom)) continue;
    e.x.push_back(x);
    e.dorsalZ.push_back(top);
    e.ventralZ.push_back(bottom);
  }
  return e;
}

std::vector<double> smoothWithin(const std::vector<double>& y, double tolerance) {
  if (y.size() < 3 || !(tolerance > 0.0)) return y;
  // The fit's largest deviation grows with λ: bisect log λ for the largest that keeps within.
  double lo = -6.0, hi = 12.0;
  if (maxDeviation(penalizedFit(y, std::pow(10.0, lo)), y) > tolerance) return y;
  if (maxDeviation(penalizedFit(y, std::pow(10.0, hi)), y) <= tolerance) return penalizedFit(y, std::pow(10.0, hi));
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (maxDeviation(penalizedFit(y, std::pow(10.0, mid)), y) <= tolerance ? lo : hi) = mid;
  }
  return penalizedFit(y, std::pow(10.0, lo));
}

CorrectionStation CurveCorrection::at(double x) const {
  return detail::stationAt(profile, stepMm, x, lerp);
}

Point3 CurveCorrection::apply(const Point3& p) const {
  if (!any()) return p;
  const CorrectionStation c = at(p.x());
  const double h = c.modelDorsalZ - c.modelVentralZ;
  double dz = 0.5 * (c.dorsalMm + c.ventralMm);
  if (h > 1e-6) {
    const double w = (p.z() - c.modelVentralZ) / h;
    if (w >= 1.0) dz = c.dorsalMm;  // flat past the back (C1 there)
    // past the belly its tangent, for half the height at most: where the height vanishes (at the
    // tips) w of a point a hair off the rails would be unbounded
    else if (w <= 0.0) dz = c.ventralMm + 2.0 * (c.dorsalMm - c.ventralMm) * std::max(w, -0.5);
    else dz = c.dorsalMm + (c.ventralMm - c.dorsalMm) * (1.0 - w) * (1.0 - w);
  }
  return {p.x(), p.y(), p.z() + dz};
}

namespace {

using detail::Placement;
using detail::smoothstep;

// Step 1: the profile's stations every step from 0 to L, with the model's edges at each (at the
// tips the outline's ends: the two rails meet there).
std::vector<CorrectionStation> modelProfile(const std::vector<Eigen::Vector2d>& model, const std::vector<double>& xs) {
  std::vector<CorrectionStation> profile(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) profile[i].xMm = xs[i];
  const LateralEdges e = edgesAt(model, std::vector<double>(xs.begin() + 1, xs.end() - 1));
  std::size_t k = 0;
  for (std::size_t i = 1; i + 1 < profile.size() && !e.x.empty(); ++i) {
    while (k + 1 < e.x.size() && e.x[k] < profile[i].xMm) ++k;
    profile[i].modelDorsalZ = e.dorsalZ[k];
    profile[i].modelVentralZ = e.ventralZ[k];
  }
  profile.front().modelDorsalZ = profile.front().modelVentralZ = 0.5 * (model.front().y() + model.back().y());
  const Eigen::Vector2d& tail = model[model.size() / 2];
  profile.back().modelDorsalZ = profile.back().modelVentralZ = tail.y();
  return profile;
}

// Step 2: the photo's edges against the model's over the measured span, smoothed; returns the
// indices of the measured stations.
std::vector<std::size_t> measureDifferences(std::vector<CorrectionStation>& profile, const std::vector<double>& xs,
                                            const std::vector<Eigen::Vector2d>& model, const std::vector<Eigen::Vector2d>& photoOutline,
                                            double L, const CorrectionOptions& o) {
  const detail::EdgeDifferences d = detail::measureEdgeDifferences(model, photoOutline, xs, o.endMarginFraction * L,
                                                                   (1.0 - o.endMarginFraction) * L, o.stepMm, o.photoToleranceMm,
                                                                   o.maxBridgeMm);
  if (d.stations.size() < 10) throwGeometryError("the photo's outline does not cover the model's body: no correction measured");
  for (std::size_t k = 0; k < d.stations.size(); ++k) {
    CorrectionStation& s = profile[d.stations[k]];
    s.measured = true;
    s.measuredDorsalMm = d.upper[k];
    s.measuredVentralMm = d.lower[k];
    s.dorsalMm = d.smoothUpper[k];
    s.ventralMm = d.smoothLower[k];
  }
  return d.stations;
}

// Step 3: outside the measured span the snout end holds the first value; the tail end
// continues the line through the last 5 % of the body (a bend grows toward the tail tip).
void extendBeyondTheMeasuredSpan(std::vector<CorrectionStation>& profile, std::size_t i0, std::size_t i1, double L) {
  for (std::size_t i = 0; i < i0; ++i) {
    profile[i].dorsalMm = profile[i0].dorsalMm;
    profile[i].ventralMm = profile[i0].ventralMm;
  }
  std::vector<double> xs, mean;
  std::vector<bool> measured;
  for (const CorrectionStation& s : profile) xs.push_back(s.xMm), mean.push_back(0.5 * (s.dorsalMm + s.ventralMm)), measured.push_back(s.measured);
  const double slope = detail::tailSlope(xs, mean, measured, i0, i1, profile[i1].xMm - 0.05 * L);
  for (std::size_t i = i1 + 1; i < profile.size(); ++i) {
    const double dx = profile[i].xMm - profile[i1].xMm;
    profile[i].dorsalMm = profile[i1].dorsalMm + slope * dx;
    profile[i].ventralMm = profile[i1].ventralMm + slope * dx;
  }
}

// Step 4: the gate, none within the tolerance and all beyond twice it.
void gate(CurveCorrection& c, const Placement& placement) {
  for (CorrectionStation& s : c.profile) {
    const double t = placement.toleranceAt(s.xMm, c.toleranceMm);
    s.toleranceMm = t;
    auto share = [t](double d) { return t > 0.0 ? smoothstep((std::abs(d) - t) / t) : 1.0; };
    s.dorsalMm *= share(s.dorsalMm);
    s.ventralMm *= share(s.ventralMm);
    summarise(s);
    c.maxMoveMm = std::max({c.maxMoveMm, std::abs(s.dorsalMm), std::abs(s.ventralMm)});
  }
}

}  // namespace

CurveCorrection computeCorrection(const CurveSet& curves, const std::vector<Eigen::Vector2d>& photoOutline,
                                  const CorrectionOptions& options) {
  const double L = curves.bodyLengthMm;
  if (!(L > 0.0) || !(options.stepMm > 0.0)) throwGeometryError("the correction needs a body length and a positive step");
  CurveCorrection out;
  out.photoToleranceMm = options.photoToleranceMm;
  out.toleranceMm = std::hypot(options.photoToleranceMm, options.curveToleranceMm);
  out.stepMm = options.stepMm;
  const std::vector<Eigen::Vector2d> model = lateralOutline(curves);
  const std::vector<double> xs = detail::correctionStations(L, options.stepMm);
  out.profile = modelProfile(model, xs);
  const std::vector<std::size_t> measured = measureDifferences(out.profile, xs, model, photoOutline, L, options);
  extendBeyondTheMeasuredSpan(out.profile, measured.front(), measured.back(), L);
  // The placement is held on the head's dorsal edge: the dorsal rail's points there.
  const Placement placement = detail::headPlacement({&curves.dorsalRail}, L, options);
  out.tiltUncertainty = placement.tilt;
  gate(out, placement);
  return out;
}

void applyCorrection(CurveSet& curves, const CurveCorrection& correction) {
  if (!correction.any()) return;
  detail::moveCurves(curves, [&correction](const Point3& p) { return correction.apply(p); });
}

}  // namespace bodymodel
