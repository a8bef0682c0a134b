#include "bodymodel/sweep.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/error.hpp"
#include "occ_geometry.hpp"

namespace bodymodel {
namespace {

using detail::toPoint;
Point3 at(const Geom_BSplineCurve& c, double t) { return toPoint(c.Value(t)); }
double frac(double x) { return x - std::floor(x); }

// Arc length along a parameter path t(τ) = t0 + τ·span, τ ∈ [0,1], by dense chords.
class ArcLength {
 public:
  ArcLength(const Geom_BSplineCurve& curve, double t0, double span, int samples)
      : t0_(t0), span_(span),
        table_(ArcLengthTable::sampled(uniformFractions(samples), [&](double tau) { return at(curve, t0 + tau * span); })) {}
  double length() const { return table_.length(); }
  // Curve parameter at arc length s from the start.
  double parameterAt(double s) const { return t0_ + span_ * table_.parameterAt(s); }
  // Arc length at path fraction τ.
  double lengthAtFraction(double tau) const { return table_.lengthAt(tau); }

 private:
  static std::vector<double> uniformFractions(int samples) {
    std::vector<double> tau(static_cast<std::size_t>(samples) + 1);
    for (int i = 0; i <= samples; ++i) tau[static_cast<std::size_t>(i)] = double(i) / samples;
    return tau;
  }
  double t0_, span_;
  ArcLengthTable table_;
};

// Monotone piecewise cubic (Fritsch–Carlson slopes, zero slope at both ends) through (x_k, y_k).
// Written out rather than taken from a library because one row of the sweep evaluates
// thousands of these with the same interval and Hermite weights.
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

struct Hermite {
  std::size_t k = 0;  // interval [x_k, x_k+1]
  double h00 = 1, h10 = 0, h01 = 0, h11 = 0, width = 1;
};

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

template <class Vec>
Vec blend(const Hermite& w, const Vec& y0, const Vec& m0, const Vec& y1, const Vec& m1) {
  return w.h00 * y0 + (w.h10 * w.width) * m0 + w.h01 * y1 + (w.h11 * w.width) * m1;
}

double monotoneValue(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m, double at) {
  const Hermite w = hermiteAt(x, at);
  return blend(w, y[w.k], m[w.k], y[w.k + 1], m[w.k + 1]);
}

// v -> points on both rails: each rail is walked by arc length, and the two walks are tied
// together at every section's contacts.
class RailPair {
 public:
  RailPair(const CurveSet& set)
      : dorsal_(*set.dorsalRail.curve), ventral_(*set.ventralRail.curve),
        dorsalLength_(dorsal_, 0.0, 1.0, 4096), ventralLength_(ventral_, 0.0, 1.0, 4096) {
    std::vector<double> aD = {0.0}, aV = {0.0};
    for (const FairedCurve& s : set.sections) {
      aD.push_back(dorsalLength_.lengthAtFraction(s.dorsal.railParameter) / dorsalLength_.length());
      aV.push_back(ventralLength_.lengthAtFraction(s.ventral.railParameter) / ventralLength_.length());
    }
    aD.push_back(1.0);
    aV.push_back(1.0);
    v_.resize(aD.size());
    for (std::size_t k = 0; k < aD.size(); ++k) {
      if (k > 0 && (aD[k] <= aD[k - 1] || aV[k] <= aV[k - 1])) {
        const FairedCurve& s = set.sections[std::min(k, set.sections.size()) - 1];
        throwGeometryError(fmt::format("section '{}' meets the rails out of order with its neighbour (its dorsal and "
                                       "ventral contacts are on opposite sides of another section's); the sections must not cross",
                                       s.name), s.source);
      }
      v_[k] = 0.5 * (aD[k] + aV[k]);
    }
    aD_ = aD;
    aV_ = aV;
    mD_ = monotoneSlopesWithEnds(v_, aD_);
    mV_ = monotoneSlopesWithEnds(v_, aV_);
    // Faired separately from noisy points, the rails end a little apart; pull their ends
    // together over the first and last few mm, so that the poles are single points and the
    // rings shrink to them without folding.
    const Point3 snout = 0.5 * (rawDorsal(0.0) + rawVentral(0.0));
    const Point3 tail = 0.5 * (rawDorsal(1.0) + rawVentral(1.0));
    dorsalEnds_ = {rawDorsal(0.0) - snout, rawDorsal(1.0) - tail};
    ventralEnds_ = {rawVentral(0.0) - snout, rawVentral(1.0) - tail};
    closeLength_ = std::min(0.45, kPoleBlendMm / meanLength());
  }
  // v of each section (without the two ends).
  std::vector<double> stations() const { return {v_.begin() + 1, v_.end() - 1}; }
  Point3 dorsal(double v) const { return rawDorsal(v) - endPull(v, dorsalEnds_); }
  Point3 ventral(double v) const { return rawVentral(v) - endPull(v, ventralEnds_); }
  double meanLength() const { return 0.5 * (dorsalLength_.length() + ventralLength_.length()); }

 private:
  // Interior slopes as Fritsch–Carlson; end slopes by the one-sided secant (not zero: the
  // mapping must keep moving at the poles).
  static std::vector<double> monotoneSlopesWithEnds(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> m = monotoneSlopes(x, y);
    const std::size_t n = x.size();
    m.front() = (y[1] - y[0]) / (x[1] - x[0]);
    m.back() = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    return m;
  }
  static constexpr double kPoleBlendMm = 3.0;  // rails are pulled together over this length at each end
  Point3 rawDorsal(double v) const {
    return at(dorsal_, dorsalLength_.parameterAt(monotoneValue(v_, aD_, mD_, v) * dorsalLength_.length()));
  }
  Point3 rawVentral(double v) const {
    return at(ventral_, ventralLength_.parameterAt(monotoneValue(v_, aV_, mV_, v) * ventralLength_.length()));
  }
  Point3 endPull(double v, const std::array<Point3, 2>& ends) const {
    auto weight = [&](double d) {  // 1 at the end, 0 from closeLength_ on, C1
      if (d >= closeLength_) return 0.0;
      const double t = d / closeLength_;
      return 1.0 - t * t * (3.0 - 2.0 * t);
    };
    return weight(v) * ends[0] + weight(1.0 - v) * ends[1];
  }
  const Geom_BSplineCurve& dorsal_;
  const Geom_BSplineCurve& ventral_;
  std::array<Point3, 2> dorsalEnds_, ventralEnds_;
  double closeLength_ = 0.0;
  ArcLength dorsalLength_, ventralLength_;
  std::vector<double> v_, aD_, aV_, mD_, mV_;
};

struct Frame {
  Point3 centre, ex, ey, ez;
  double height = 0.0;
};

Frame frameAt(const RailPair& rails, double v) {
  Frame f;
  const Point3 d = rails.dorsal(v), w = rails.ventral(v);
  f.centre = 0.5 * (d + w);
  f.height = (d - w).norm();
  f.ez = f.height > 0 ? Point3((d - w) / f.height) : Point3::UnitZ();
  const double dv = 1e-4;
  const double v0 = std::max(0.0, v - dv), v1 = std::min(1.0, v + dv);
  Point3 tangent = 0.5 * (rails.dorsal(v1) + rails.ventral(v1)) - 0.5 * (rails.dorsal(v0) + rails.ventral(v0));
  tangent -= tangent.dot(f.ez) * f.ez;
  f.ex = tangent.norm() > 1e-12 ? Point3(tangent.normalized()) : Point3::UnitX();
  f.ey = f.ez.cross(f.ex);
  return f;
}

// A section resampled at the common u and written in its rail frame.
struct SectionShape {
  std::vector<Point3> local;   // normalized samples at u_j = j/N
  std::vector<Point3> body;    // the same samples in the body frame (snapped to the rails)
  std::vector<Point3> faired;  // the samples on the faired section, before snapping
};

SectionShape sampleSection(const FairedCurve& s, const Frame& f, const Point3& dorsalPoint, const Point3& ventralPoint,
                           int samples, bool maintainHeight) {
  const Geom_BSplineCurve& c = *s.curve;
  const double sD = s.dorsal.sectionParameter, sV = s.ventral.sectionParameter;
  const double forward = frac(sV - sD);
  if (forward < 1e-6 || forward > 1 - 1e-6)
    throwGeometryError(fmt::format("section '{}' touches both rails at one place; cannot place its seam on the dorsal rail", s.name),
                       s.source);
  auto sideOf = [&](double t) { return (at(c, t) - f.centre).dot(f.ey); };
  const double yForward = sideOf(sD + 0.5 * forward), yBackward = sideOf(sD - 0.5 * (1 - forward));
  if (yForward * yBackward >= 0)
    throwGeometryError(fmt::format("section '{}' does not pass to the left and to the right of the line between its rail contacts; "
                                   "cannot place the seam and the ventral point", s.name), s.source);
  const double dir = yForward > 0 ? 1.0 : -1.0;
  const double spanRight = dir > 0 ? forward : 1 - forward;
  const ArcLength right(c, sD, dir * spanRight, 1024), left(c, sV, dir * (1 - spanRight), 1024);
  const Point3 gapD = dorsalPoint - at(c, sD), gapV = ventralPoint - at(c, sV);
  SectionShape shape;
  const int half = samples / 2;
  for (int j = 0; j < samples; ++j) {
    const double u = double(j) / samples;
    const ArcLength& part = j < half ? right : left;
    const double fraction = double(j < half ? j : j - half) / half;
    Point3 p = at(c, part.parameterAt(fraction * part.length()));
    shape.faired.push_back(p);
    const double cu = std::cos(M_PI * u);
    p += cu * cu * gapD + (1 - cu * cu) * gapV;  // snap onto both rails, smoothly
    shape.body.push_back(p);
    const Point3 r = p - f.centre;
    if (maintainHeight) shape.local.push_back({r.dot(f.ex), r.dot(f.ey), r.dot(f.ez) / f.height});
    else shape.local.push_back(Point3(r.dot(f.ex), r.dot(f.ey), r.dot(f.ez)) / f.height);
  }
  // The blend stays free of folds only if every section is star-shaped around the midpoint of
  // its rail contacts: the angle around it must grow with u.
  double previous = 0.0;
  for (int j = 1; j <= samples; ++j) {
    const Point3& q = shape.local[j % samples];
    double angle = std::atan2(q.y(), q.z());
    if (angle < 0) angle += 2 * M_PI;
    if (j == samples) angle = 2 * M_PI;
    if (angle <= previous - 1e-9)
      throwGeometryError(fmt::format("section '{}' folds back on itself seen from the midpoint of its rail contacts (near u = {:.2f}); "
                                     "the swept surface would self-intersect", s.name, double(j) / samples), s.source);
    previous = std::max(previous, angle);
  }
  return shape;
}

// Knots along the body: `spans` uniform spans, plus enough knots inside every interval
// between two sections that each section can be reproduced on its own (dense sections at
// the head would otherwise share spans).
std::vector<double> alongKnots(int spans, const std::vector<double>& stations) {
  std::vector<double> knots = uniformBreaks(spans);
  for (std::size_t k = 1; k < stations.size(); ++k) {
    const double a = stations[k - 1], b = stations[k];
    const auto inside = std::count_if(knots.begin(), knots.end(), [&](double t) { return t > a && t < b; });
    if (inside < 2)
      for (int q = 1; q <= 2; ++q) knots.push_back(a + (b - a) * q / 3.0);
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end(), [](double x, double y) { return y - x < 1e-7; }), knots.end());
  return knots;
}

}  // namespace

double closestPointOnSurface(const Geom_BSplineSurface& surface, const Point3& p, double& u, double& v) {
  double distance = 0.0;
  double damping = 1e-9;
  for (int iter = 0; iter < 30; ++iter) {
    gp_Pnt s;
    gp_Vec su, sv;
    surface.D1(u, v, s, su, sv);
    const Eigen::Vector3d r = toPoint(s) - p, a(su.X(), su.Y(), su.Z()), b(sv.X(), sv.Y(), sv.Z());
    distance = r.norm();
    Eigen::Matrix2d h;
    h << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
    h += damping * (h.trace() + 1e-12) * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d g(r.dot(a), r.dot(b));
    Eigen::Vector2d step = -h.ldlt().solve(g);
    step = step.cwiseMax(-0.02).cwiseMin(0.02);
    double nu = frac(u + step.x()), nv = std::clamp(v + step.y(), 0.0, 1.0);
    const double trial = (toPoint(surface.Value(nu, nv)) - p).norm();
    if (trial > distance) {
      damping *= 10;
      if (damping > 1e6) break;
      continue;
    }
    damping = std::max(damping * 0.3, 1e-12);
    u = nu;
    v = nv;
    distance = trial;
    if (step.norm() < 1e-11) break;
  }
  return distance;
}

SurfaceDistance::SurfaceDistance(const Geom_BSplineSurface& surface, int around, int along) : surface_(surface) {
  samples_.reserve(static_cast<std::size_t>(around) * (along + 1));
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double u = double(i) / around, v = double(j) / along;
      samples_.push_back({toPoint(surface.Value(u, v)), u, v});
    }
  std::sort(samples_.begin(), samples_.end(), [](const Sample& a, const Sample& b) { return a.point.x() < b.point.x(); });
}

double SurfaceDistance::operator()(const Point3& p, double* uOut, double* vOut) const {
  const Sample* best = nullptr;
  double bestD = 1e300;
  // Widen the x window until it holds a sample closer than the window is wide.
  for (double window = 2.0; !best || std::sqrt(bestD) > window; window *= 2.0) {
    const auto lo = std::lower_bound(samples_.begin(), samples_.end(), p.x() - window,
                                     [](const Sample& s, double x) { return s.point.x() < x; });
    const auto hi = std::upper_bound(samples_.begin(), samples_.end(), p.x() + window,
                                     [](double x, const Sample& s) { return x < s.point.x(); });
    for (auto it = lo; it != hi; ++it) {
      const double d = (it->point - p).squaredNorm();
      if (d < bestD) bestD = d, best = &*it;
    }
    if (window > 1e6) break;
  }
  double u = best->u, v = best->v;
  const double d = closestPointOnSurface(surface_, p, u, v);
  if (uOut) *uOut = u;
  if (vOut) *vOut = v;
  return d;
}

SurfaceDeviation measureDeviation(const Geom_BSplineSurface& surface, const CurveSet& curves) {
  SurfaceDeviation result;
  const SurfaceDistance distance(surface);
  std::vector<PointDeviation> all;
  double sumAll = 0.0;
  auto measureCurve = [&](const FairedCurve& c) {
    CurveDeviation d{c.name, c.role, c.points.size(), 0.0, 0.0};
    double sum = 0.0;
    for (const DigitizedPoint& dp : c.points) {
      const double dist = distance(dp.position);
      sum += dist * dist;
      d.maxMm = std::max(d.maxMm, dist);
      all.push_back({dp.source, c.name, dist});
    }
    sumAll += sum;
    d.rmsMm = c.points.empty() ? 0.0 : std::sqrt(sum / c.points.size());
    result.curves.push_back(d);
  };
  measureCurve(curves.dorsalRail);
  measureCurve(curves.ventralRail);
  for (const FairedCurve& s : curves.sections) measureCurve(s);
  result.points = all.size();
  result.rmsMm = all.empty() ? 0.0 : std::sqrt(sumAll / all.size());
  for (const auto& c : result.curves) result.maxMm = std::max(result.maxMm, c.maxMm);
  std::stable_sort(all.begin(), all.end(), [](const PointDeviation& a, const PointDeviation& b) { return a.distanceMm > b.distanceMm; });
  all.resize(std::min<std::size_t>(all.size(), 10));
  result.worst = std::move(all);
  return result;
}

BodySurface sweepSurface(const CurveSet& set, const SweepOptions& o) {
  if (set.sections.size() < 2) throwGeometryError("the sweep needs at least 2 sections");
  if (o.samplesAround < 16 || o.samplesAround % 2 != 0) throwInputError({}, "samplesAround must be an even number of at least 16");
  const RailPair rails(set);
  BodySurface result;
  result.stations = rails.stations();

  // Compatible sections in their rail frames.
  const int n = o.samplesAround;
  std::vector<SectionShape> shapes;
  std::vector<double> heights;
  for (std::size_t k = 0; k < set.sections.size(); ++k) {
    const Frame f = frameAt(rails, result.stations[k]);
    shapes.push_back(sampleSection(set.sections[k], f, rails.dorsal(result.stations[k]), rails.ventral(result.stations[k]), n,
                                   o.maintainHeight));
    heights.push_back(f.height);
  }
  // Monotone slopes of every sample component across the stations.
  const std::size_t sectionCount = shapes.size();
  std::vector<std::vector<Point3>> slopes(sectionCount, std::vector<Point3>(n));
  {
    std::vector<double> y(sectionCount);
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < 3; ++c) {
        for (std::size_t k = 0; k < sectionCount; ++k) y[k] = shapes[k].local[j][c];
        const std::vector<double> m = monotoneSlopes(result.stations, y);
        for (std::size_t k = 0; k < sectionCount; ++k) slopes[k][j][c] = m[k];
      }
  }

  // Rows of the swept grid: evenly along the rails, plus one exactly at every section.
  std::vector<double> rows;
  const int rowCount = std::max(40, static_cast<int>(std::ceil(rails.meanLength() / o.sampleSpacingMm)));
  for (int i = 0; i <= rowCount; ++i) rows.push_back(double(i) / rowCount);
  for (double v : result.stations) rows.push_back(v);
  for (std::size_t k = 1; k < result.stations.size(); ++k)  // every interval gets rows of its own
    for (int q = 1; q < 12; ++q) rows.push_back(result.stations[k - 1] + (result.stations[k] - result.stations[k - 1]) * q / 12.0);
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end(), [](double a, double b) { return b - a < 1e-9; }), rows.end());

  const Point3 snout = 0.5 * (rails.dorsal(0.0) + rails.ventral(0.0));
  const Point3 tail = 0.5 * (rails.dorsal(1.0) + rails.ventral(1.0));
  const Eigen::Index rCount = static_cast<Eigen::Index>(rows.size());
  std::array<Eigen::MatrixXd, 3> grid;
  for (auto& g : grid) g.resize(rCount, n);
  const double firstStation = result.stations.front(), lastStation = result.stations.back();
  for (Eigen::Index r = 0; r < rCount; ++r) {
    const double v = rows[static_cast<std::size_t>(r)];
    if (r == 0 || r == rCount - 1) {
      const Point3& pole = r == 0 ? snout : tail;
      for (int j = 0; j < n; ++j)
        for (int c = 0; c < 3; ++c) grid[c](r, j) = pole[c];
      continue;
    }
    const Frame f = frameAt(rails, v);
    if (f.ez.z() <= 0.0) {
      throwGeometryError(fmt::format("the dorsal rail passes below the ventral rail near x = {:.1f} mm; the rails must not cross",
                                     f.centre.x()), set.dorsalRail.source);
    }
    const Hermite w = hermiteAt(result.stations, v);
    // Beyond the end sections with "maintain height" the width still shrinks with the rails,
    // so that the poles close.
    double widthScale = 1.0;
    if (o.maintainHeight && v < firstStation) widthScale = f.height / heights.front();
    if (o.maintainHeight && v > lastStation) widthScale = f.height / heights.back();
    for (int j = 0; j < n; ++j) {
      const Point3 q = blend(w, shapes[w.k].local[j], slopes[w.k][j], shapes[w.k + 1].local[j], slopes[w.k + 1][j]);
      const Point3 p = o.maintainHeight
                           ? Point3(f.centre + widthScale * (q.x() * f.ex + q.y() * f.ey) + f.height * q.z() * f.ez)
                           : Point3(f.centre + f.height * (q.x() * f.ex + q.y() * f.ey + q.z() * f.ez));
      for (int c = 0; c < 3; ++c) grid[c](r, j) = p[c];
    }
  }

  // Least-squares tensor fit, refined until it reproduces the grid within the tolerance.
  std::vector<double> us(n);
  for (int j = 0; j < n; ++j) us[j] = double(j) / n;
  int nu = o.controlPointsAround > 0 ? o.controlPointsAround : 48;
  int nv = o.controlPointsAlong > 0 ? o.controlPointsAlong : 60;
  const bool automatic = o.controlPointsAround <= 0 || o.controlPointsAlong <= 0;
  if (nu < 4 || nv < 4) throwInputError({}, "a surface needs at least 4 control points around and along");
  for (int round = 0;; ++round) {
    nu = std::min(nu, n / 2);
    nv = std::min<int>(nv, static_cast<int>(rCount / 2));
    // Rebuild takes exactly the asked counts; the automatic fit adds knots between dense sections.
    const std::vector<double> vKnots = automatic ? alongKnots(nv - 3, result.stations) : alongKnots(nv - 3, {});
    const BSplineBasis basisU = BSplineBasis::uniformPeriodic(nu, 3), basisV = BSplineBasis::clamped(vKnots, 3);
    const int poleRows = basisV.poles;
    const Eigen::MatrixXd bu = basisU.matrix(us);
    const Eigen::MatrixXd bv = basisV.matrix(rows);
    const Eigen::LDLT<Eigen::MatrixXd> solveU(bu.transpose() * bu);
    const Eigen::MatrixXd bvInner = bv.middleCols(1, poleRows - 2);
    const Eigen::LDLT<Eigen::MatrixXd> solveV(bvInner.transpose() * bvInner);
    std::array<Eigen::MatrixXd, 3> poles;
    double uError = 0.0, totalError = 0.0;
    std::array<Eigen::MatrixXd, 3> rowFit;
    for (int c = 0; c < 3; ++c) {
      // rows -> u control points, then columns -> v control points with the poles fixed
      const Eigen::MatrixXd z = solveU.solve(bu.transpose() * grid[c].transpose()).transpose();  // rCount × nu
      rowFit[c] = z * bu.transpose();
      Eigen::MatrixXd inner = z - bv.col(0) * Eigen::RowVectorXd::Constant(nu, snout[c]) -
                              bv.col(poleRows - 1) * Eigen::RowVectorXd::Constant(nu, tail[c]);
      poles[c].resize(poleRows, nu);
      poles[c].row(0).setConstant(snout[c]);
      poles[c].row(poleRows - 1).setConstant(tail[c]);
      poles[c].middleRows(1, poleRows - 2) = solveV.solve(bvInner.transpose() * inner);
    }
    Eigen::MatrixXd du2 = Eigen::MatrixXd::Zero(rCount, n), dt2 = Eigen::MatrixXd::Zero(rCount, n);
    for (int c = 0; c < 3; ++c) {
      du2 += (rowFit[c] - grid[c]).cwiseAbs2();
      dt2 += (bv * poles[c] * bu.transpose() - grid[c]).cwiseAbs2();
    }
    uError = std::sqrt(du2.maxCoeff());
    totalError = std::sqrt(dt2.maxCoeff());
    result.surface = detail::makeOccSurface(basisU, basisV, poles);
    result.controlPointsAround = nu;
    result.controlPointsAlong = poleRows;
    result.gridFitMaxMm = totalError;
    if (!automatic || totalError <= o.toleranceMm) break;
    if (round >= o.maxRefinements || (nu >= n / 2 && nv >= rCount / 2)) {
      throwGeometryError(fmt::format("the surface cannot reproduce the swept curves within {:.3f} mm (reached {:.3f} mm with {}x{} "
                                     "control points); the sections may change too abruptly", o.toleranceMm, totalError, nu, nv));
    }
    if (uError > 0.5 * o.toleranceMm) nu = static_cast<int>(std::ceil(nu * 1.4));
    if (totalError - uError > 0.5 * o.toleranceMm || uError <= 0.5 * o.toleranceMm) nv = static_cast<int>(std::ceil(nv * 1.4));
  }

  // How closely the surface honours the faired curves themselves.
  double curveMax = 0.0;
  for (std::size_t k = 0; k < set.sections.size(); ++k) {
    for (int j = 0; j < n; j += 4) {
      double u = us[j], v = result.stations[k];
      curveMax = std::max(curveMax, closestPointOnSurface(*result.surface, shapes[k].faired[j], u, v));
    }
  }
  for (int i = 1; i < 200; ++i) {
    const double v = i / 200.0;
    double u = 0.0, vv = v;
    curveMax = std::max(curveMax, closestPointOnSurface(*result.surface, rails.dorsal(v), u, vv));
    u = 0.5;
    vv = v;
    curveMax = std::max(curveMax, closestPointOnSurface(*result.surface, rails.ventral(v), u, vv));
  }
  result.curveMaxMm = curveMax;
  result.raw = measureDeviation(*result.surface, set);
  return result;
}

}  // namespace bodymodel
