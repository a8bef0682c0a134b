#include "bodymodel/sweep.hpp"

#include "bodymodel/parallel.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/error.hpp"
#include "monotone_cubic.hpp"
#include "occ_geometry.hpp"
#include "sweep_steps.hpp"

namespace bodymodel {
namespace detail {
namespace {

Point3 at(const Geom_BSplineCurve& c, double t) { return toPoint(c.Value(t)); }

std::vector<double> uniformFractions(int samples) {
  std::vector<double> tau(static_cast<std::size_t>(samples) + 1);
  for (int i = 0; i <= samples; ++i) tau[static_cast<std::size_t>(i)] = double(i) / samples;
  return tau;
}

// Interior slopes as Fritsch–Carlson; end slopes by the one-sided secant (not zero: the
// mapping from v to a rail must keep moving at the poles).
std::vector<double> monotoneSlopesWithEnds(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> m = monotoneSlopes(x, y);
  const std::size_t n = x.size();
  m.front() = (y[1] - y[0]) / (x[1] - x[0]);
  m.back() = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
  return m;
}

// The sections must meet both rails in one order: a section whose dorsal and ventral arc
// fractions are on opposite sides of its neighbour's would cross it.
void checkContactOrder(const CurveSet& set, const std::vector<double>& aD, const std::vector<double>& aV) {
  for (std::size_t k = 1; k < aD.size(); ++k)
    if (aD[k] <= aD[k - 1] || aV[k] <= aV[k - 1]) {
      const FairedCurve& s = set.sections[std::min(k, set.sections.size()) - 1];
      throwGeometryError(fmt::format("section '{}' meets the rails out of order with its neighbour (its dorsal and "
                                     "ventral contacts are on opposite sides of another section's); the sections must not cross",
                                     s.name), s.source);
    }
}

constexpr double kThinSectionMm = 2.0;  // a section narrower than this is "thin" in the fold's hint

// The blend stays free of folds only if every section is star-shaped around the midpoint of
// its rail contacts: the angle around it must grow with u. `widthMm`: the section's width
// across its rail frame, for the hint: a thin section (a tail's blade) is folded by the
// stylus's own scatter, which the user cannot fix point by point. `mmY`, `mmZ`: mm per local unit.
void checkStarShaped(const FairedCurve& s, const std::vector<Point3>& local, double widthMm, double mmY, double mmZ) {
  const int samples = static_cast<int>(local.size());
  double previous = 0.0;
  for (int j = 1; j <= samples; ++j) {
    const Point3& q = local[j % samples];
    double angle = std::atan2(q.y(), q.z());
    if (angle < 0) angle += 2 * M_PI;
    if (j == samples) angle = 2 * M_PI;
    if (angle <= previous - 1e-9) {
      // How far back, in mm: the sample's distance across the ray it fell behind.
      const double y = q.y() * mmY, z = q.z() * mmZ, back = std::atan2(y, z) - std::atan2(std::sin(previous) * mmY, std::cos(previous) * mmZ);
      const double stepMm = std::hypot(y, z) * std::abs(std::sin(back));
      throwGeometryError(fmt::format("section '{}' folds back on itself seen from the midpoint of its rail contacts (near u = {:.2f}, "
                                     "by {:.3f} mm); the swept surface would self-intersect. It is {:.2f} mm wide{}", s.name,
                                     double(j) / samples, stepMm, widthMm, widthMm < kThinSectionMm ? ": so thin a section is "
                                     "folded by the stylus's own scatter; leave it out of the session (the sweep carries its "
                                     "neighbour's shape) or trace it again with the stylus held in the section's plane" : ": trace "
                                     "it again so that it runs once around its rail contacts' midpoint, or leave it out"), s.source);
    }
    previous = std::max(previous, angle);
  }
}

// Monotone slopes across the stations of every sample coordinate: slopes[k][j][c].
std::vector<std::vector<Point3>> sampleSlopes(const CompatibleSections& sections, const std::vector<double>& stations) {
  const std::size_t count = sections.shapes.size();
  const int n = static_cast<int>(sections.shapes.front().local.size());
  std::vector<std::vector<Point3>> slopes(count, std::vector<Point3>(n));
  std::vector<double> y(count);
  for (int j = 0; j < n; ++j)
    for (int c = 0; c < 3; ++c) {
      for (std::size_t k = 0; k < count; ++k) y[k] = sections.shapes[k].local[j][c];
      const std::vector<double> m = monotoneSlopes(stations, y);
      for (std::size_t k = 0; k < count; ++k) slopes[k][j][c] = m[k];
    }
  return slopes;
}

// One least-squares fit of the grid: `nu` poles around, clamped on `vBreaks` along, the first
// and last pole rows fixed to the poles. Errors are the largest distances from the grid of
// the rows' fit (u only) and of the whole surface.
struct TensorFit {
  BSplineBasis u, v;
  std::array<Eigen::MatrixXd, 3> poles;  // coordinate c of pole (i around, j along): poles[c](j, i)
  double rowErrorMm = 0.0, errorMm = 0.0;
};

TensorFit fitTensor(const SweptGrid& g, int nu, const std::vector<double>& vBreaks, int threads) {
  TensorFit f{BSplineBasis::uniformPeriodic(nu, 3), BSplineBasis::clamped(vBreaks, 3), {}, 0.0, 0.0};
  const int poleRows = f.v.poles;
  const Eigen::MatrixXd bu = f.u.matrix(g.us);
  const Eigen::MatrixXd bv = f.v.matrix(g.rows);
  const Eigen::LDLT<Eigen::MatrixXd> solveU(bu.transpose() * bu);
  const Eigen::MatrixXd bvInner = bv.middleCols(1, poleRows - 2);
  const Eigen::LDLT<Eigen::MatrixXd> solveV(bvInner.transpose() * bvInner);
  std::array<Eigen::MatrixXd, 3> rowFit;
  parallelFor(3, threads, [&](std::size_t c) {
    // rows -> u control points, then columns -> v control points with the poles fixed
    const Eigen::MatrixXd z = solveU.solve(bu.transpose() * g.xyz[c].transpose()).transpose();  // rows × nu
    rowFit[c] = z * bu.transpose();
    Eigen::MatrixXd inner = z - bv.col(0) * Eigen::RowVectorXd::Constant(nu, g.snout[c]) -
                            bv.col(poleRows - 1) * Eigen::RowVectorXd::Constant(nu, g.tail[c]);
    f.poles[c].resize(poleRows, nu);
    f.poles[c].row(0).setConstant(g.snout[c]);
    f.poles[c].row(poleRows - 1).setConstant(g.tail[c]);
    f.poles[c].middleRows(1, poleRows - 2) = solveV.solve(bvInner.transpose() * inner);
  }, 1);
  const Eigen::Index rCount = static_cast<Eigen::Index>(g.rows.size()), n = static_cast<Eigen::Index>(g.us.size());
  Eigen::MatrixXd du2 = Eigen::MatrixXd::Zero(rCount, n), dt2 = Eigen::MatrixXd::Zero(rCount, n);
  for (int c = 0; c < 3; ++c) {
    du2 += (rowFit[c] - g.xyz[c]).cwiseAbs2();
    dt2 += (bv * f.poles[c] * bu.transpose() - g.xyz[c]).cwiseAbs2();
  }
  f.rowErrorMm = std::sqrt(du2.maxCoeff());
  f.errorMm = std::sqrt(dt2.maxCoeff());
  return f;
}

}  // namespace

void straightenMicroFolds(std::vector<Point3>& local, double mmY, double mmZ, double microFoldMm) {
  const int samples = static_cast<int>(local.size());
  double previous = 0.0;
  for (int j = 1; j < samples; ++j) {
    Point3& q = local[j];
    const double y = q.y() * mmY, z = q.z() * mmZ, r = std::hypot(y, z);
    double angle = std::atan2(y, z);
    if (angle < 0) angle += 2 * M_PI;
    const double behind = previous - angle;  // a small angle: a large one (a sample past the seam) is a fold
    if (behind > 0.0 && behind < 0.5 * M_PI && r * std::sin(behind) <= microFoldMm) {
      q.y() = r * std::sin(previous) / mmY;
      q.z() = r * std::cos(previous) / mmZ;
      angle = previous;
    }
    previous = std::max(previous, angle);
  }
}

CurvePathLength::CurvePathLength(const Geom_BSplineCurve& curve, double t0, double span, int samples)
    : t0_(t0), span_(span),
      table_(ArcLengthTable::sampled(uniformFractions(samples), [&](double tau) { return at(curve, t0 + tau * span); })) {}

RailPair::RailPair(const CurveSet& set)
    : dorsal_(*set.dorsalRail.curve), ventral_(*set.ventralRail.curve),
      dorsalLength_(dorsal_, 0.0, 1.0, 4096), ventralLength_(ventral_, 0.0, 1.0, 4096) {
  aD_ = {0.0};
  aV_ = {0.0};
  for (const FairedCurve& s : set.sections) {
    aD_.push_back(dorsalLength_.lengthAtFraction(s.dorsal.railParameter) / dorsalLength_.length());
    aV_.push_back(ventralLength_.lengthAtFraction(s.ventral.railParameter) / ventralLength_.length());
  }
  aD_.push_back(1.0);
  aV_.push_back(1.0);
  checkContactOrder(set, aD_, aV_);
  for (std::size_t k = 0; k < aD_.size(); ++k) v_.push_back(0.5 * (aD_[k] + aV_[k]));
  mD_ = monotoneSlopesWithEnds(v_, aD_);
  mV_ = monotoneSlopesWithEnds(v_, aV_);
  // Faired separately from noisy points, the rails end a little apart; pull their ends
  // together over the first and last few mm, so that the poles are single points and the
  // rings shrink to them without folding. The poles are the snout and tail tips of the body
  // frame (the midpoints of the digitized rail ends: the origin and x = body length), so that
  // the surface and its meshes span exactly the body length. (A curve set made without a frame
  // has no length: its poles are the midpoints of the faired ends.)
  const bool framed = set.bodyLengthMm > 0.0;
  const Point3 snout = framed ? Point3(set.snoutTipShift) : Point3(0.5 * (rawDorsal(0.0) + rawVentral(0.0)));
  const Point3 tail = framed ? Point3(Point3(set.bodyLengthMm, 0.0, 0.0) + set.tailTipShift)
                             : Point3(0.5 * (rawDorsal(1.0) + rawVentral(1.0)));
  dorsalEnds_ = {rawDorsal(0.0) - snout, rawDorsal(1.0) - tail};
  ventralEnds_ = {rawVentral(0.0) - snout, rawVentral(1.0) - tail};
  closeLength_ = std::min(0.45, kPoleBlendMm / meanLength());
}

Point3 RailPair::rawDorsal(double v) const {
  return at(dorsal_, dorsalLength_.parameterAt(monotoneValue(v_, aD_, mD_, v) * dorsalLength_.length()));
}

Point3 RailPair::rawVentral(double v) const {
  return at(ventral_, ventralLength_.parameterAt(monotoneValue(v_, aV_, mV_, v) * ventralLength_.length()));
}

Point3 RailPair::endPull(double v, const std::array<Point3, 2>& ends) const {
  auto weight = [&](double d) {  // 1 at the end, 0 from closeLength_ on, C1
    if (d >= closeLength_) return 0.0;
    const double t = d / closeLength_;
    return 1.0 - t * t * (3.0 - 2.0 * t);
  };
  return weight(v) * ends[0] + weight(1.0 - v) * ends[1];
}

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
  // At a blunt end the rails run almost straight at each other: the midline's tangent is then
  // nearly along e_z, and what is left of it can point anywhere (even back toward the snout,
  // which mirrors the ring, or tilts it so far that it bulges past the tip). Where it leaves the
  // body axis (+x of the body frame) by more than 20°, e_x blends into the axis, reaching it at
  // 45°; a bent cast's midline stays well within 20° of its axis.
  Point3 axis = Point3::UnitX() - f.ez.x() * f.ez;
  axis = axis.norm() > 1e-12 ? Point3(axis.normalized()) : Point3::UnitX();
  f.ex = tangent.norm() > 1e-12 ? Point3(tangent.normalized()) : axis;
  const double limit = std::cos(M_PI / 9), axial = std::cos(M_PI / 4), c = f.ex.dot(axis);
  if (c < limit) {
    const double t = std::clamp((c - axial) / (limit - axial), 0.0, 1.0), s = t * t * (3.0 - 2.0 * t);
    const Point3 blended = s * f.ex + (1.0 - s) * axis;
    f.ex = blended.norm() > 1e-12 ? Point3(blended.normalized()) : axis;
  }
  f.ey = f.ez.cross(f.ex);
  return f;
}

namespace {
// Width of a section across its rail frame (e_y), mm.
double sectionWidthMm(const SectionShape& shape, double heightMm, bool maintainHeight) {
  double lo = 0.0, hi = 0.0;
  for (const Point3& q : shape.local) lo = std::min(lo, q.y()), hi = std::max(hi, q.y());
  return (hi - lo) * (maintainHeight ? 1.0 : heightMm);
}
}  // namespace

SectionShape sampleSection(const FairedCurve& s, const Frame& f, const Point3& dorsalPoint, const Point3& ventralPoint,
                           int samples, bool maintainHeight, double microFoldMm) {
  const Geom_BSplineCurve& c = *s.curve;
  const double sD = s.dorsal.sectionParameter, sV = s.ventral.sectionParameter;
  const double forward = wrapPeriodic(sV - sD);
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
  const CurvePathLength right(c, sD, dir * spanRight, 1024), left(c, sV, dir * (1 - spanRight), 1024);
  const Point3 gapD = dorsalPoint - at(c, sD), gapV = ventralPoint - at(c, sV);
  SectionShape shape;
  const int half = samples / 2;
  for (int j = 0; j < samples; ++j) {
    const double u = double(j) / samples;
    const CurvePathLength& part = j < half ? right : left;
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
  const double mmY = maintainHeight ? 1.0 : f.height, mmZ = f.height;
  straightenMicroFolds(shape.local, mmY, mmZ, microFoldMm);
  checkStarShaped(s, shape.local, sectionWidthMm(shape, f.height, maintainHeight), mmY, mmZ);
  return shape;
}

CompatibleSections sampleCompatibleSections(const CurveSet& set, const RailPair& rails, const std::vector<double>& stations,
                                            const SweepOptions& o) {
  CompatibleSections out;
  for (std::size_t k = 0; k < set.sections.size(); ++k) {
    const Frame f = frameAt(rails, stations[k]);
    out.shapes.push_back(sampleSection(set.sections[k], f, rails.dorsal(stations[k]), rails.ventral(stations[k]), o.samplesAround,
                                       o.maintainHeight, o.toleranceMm));
    out.heights.push_back(f.height);
  }
  return out;
}

TailWidth tailWidth(const CompatibleSections& sections, const std::vector<double>& stations, const RailPair& rails,
                    const Point3& tail, const SweepOptions& o) {
  TailWidth t;
  const std::size_t last = sections.shapes.size() - 1;
  t.lastCentre = frameAt(rails, stations[last]).centre;
  t.reachMm = (tail - t.lastCentre).norm();
  if (t.reachMm > 1e-9) t.towardTip = (tail - t.lastCentre) / t.reachMm;
  t.lastHeightMm = sections.heights[last];
  t.lastWidthMm = sectionWidthMm(sections.shapes[last], t.lastHeightMm, o.maintainHeight);
  t.minWidthMm = 2.0 * TailWidth::kMinHalfWidthTolerances * o.toleranceMm;
  // The trend is taken over at least half the distance it is carried (from the last section
  // back to the nearest one that far ahead, or the first): two sections a few mm apart differ
  // by their noise, and that carried 85 mm to a knifefish's tail pinched it.
  std::size_t previous = last - 1;
  while (previous > 0 && (t.lastCentre - frameAt(rails, stations[previous]).centre).dot(t.towardTip) < 0.5 * t.reachMm) --previous;
  const double apart = (t.lastCentre - frameAt(rails, stations[previous]).centre).dot(t.towardTip);
  const double previousHeight = sections.heights[previous];
  const double previousRatio = sectionWidthMm(sections.shapes[previous], previousHeight, o.maintainHeight) / previousHeight;
  // A change under kMinTrend of the ratio is the sections' noise (a trunk that only tapers).
  const double lastRatio = t.lastHeightMm > 0.0 ? t.lastWidthMm / t.lastHeightMm : 0.0;
  const bool shortTail = t.reachMm <= TailWidth::kMaxTrendReach * rails.meanLength();
  if (shortTail && apart > 1e-6 && lastRatio < (1.0 - TailWidth::kMinTrend) * previousRatio)
    t.ratioSlope = (lastRatio - previousRatio) / apart;
  return t;
}

double TailWidth::factor(const Point3& centre, double heightMm, bool closing) {
  const double carried = lastHeightMm > 0.0 ? lastWidthMm * heightMm / lastHeightMm : 0.0;  // the ratio kept
  if (carried <= 0.0) return 1.0;
  const double behind = std::clamp((centre - lastCentre).dot(towardTip), 0.0, reachMm);
  const double lastRatio = lastWidthMm / lastHeightMm, ratio = std::max(0.0, lastRatio + ratioSlope * behind);
  double f = std::min(1.0, ratio / lastRatio);  // exactly 1 where nothing narrows: the carried shape as before
  f = std::min(1.0, std::max({f, TailWidth::kMinFactor, minWidthMm / carried}));
  // The factor never grows toward the tip either: where the rails run at each other at a blunt
  // tail, the rings crowd into one plane and must nest, each inside the one before (a width
  // held at a floor while the height shrinks would not).
  smallestFactor = std::min(smallestFactor, f);
  if (!closing) return smallestFactor;
  if (closingHeightMm <= 0.0) closingHeightMm = heightMm, closingFactor = smallestFactor;
  // h (1 - (1 - f0) h / h0) grows with h for f0 >= 1/2 (kMinFactor): the rings nest.
  return 1.0 - (1.0 - closingFactor) * std::min(1.0, heightMm / closingHeightMm);
}

std::vector<double> sweptRows(double meanRailLengthMm, const std::vector<double>& stations, double sampleSpacingMm) {
  std::vector<double> rows;
  const int rowCount = std::max(40, static_cast<int>(std::ceil(meanRailLengthMm / sampleSpacingMm)));
  for (int i = 0; i <= rowCount; ++i) rows.push_back(double(i) / rowCount);
  for (double v : stations) rows.push_back(v);
  for (std::size_t k = 1; k < stations.size(); ++k)  // every interval gets rows of its own
    for (int q = 1; q < 12; ++q) rows.push_back(stations[k - 1] + (stations[k] - stations[k - 1]) * q / 12.0);
  return sortedDistinct(std::move(rows), 1e-9);
}

SweptGrid buildSweptGrid(const RailPair& rails, const CompatibleSections& sections, const std::vector<double>& stations,
                         const SweepOptions& o, const SourceLocation& dorsalRailSource) {
  const int n = o.samplesAround;
  SweptGrid g;
  g.rows = sweptRows(rails.meanLength(), stations, o.sampleSpacingMm);
  for (int j = 0; j < n; ++j) g.us.push_back(double(j) / n);
  g.snout = 0.5 * (rails.dorsal(0.0) + rails.ventral(0.0));
  g.tail = 0.5 * (rails.dorsal(1.0) + rails.ventral(1.0));
  const auto slopes = sampleSlopes(sections, stations);
  const Eigen::Index rCount = static_cast<Eigen::Index>(g.rows.size());
  for (auto& x : g.xyz) x.resize(rCount, n);
  const double firstStation = stations.front(), lastStation = stations.back();
  // Beyond the end sections a section's own lean along the body (its tilt and wobble, the
  // local x) is faded out with the distance to the pole. Carried at full size into a blunt
  // end, where the rings crowd together in x, it would push rings past each other and past
  // the pole (a fold at the tail tip; meshes reaching beyond the body length).
  const Point3 firstCentre = frameAt(rails, firstStation).centre, lastCentre = frameAt(rails, lastStation).centre;
  const double firstReach = (firstCentre - g.snout).norm(), lastReach = (lastCentre - g.tail).norm();
  TailWidth tail = tailWidth(sections, stations, rails, g.tail, o);
  for (Eigen::Index r = 0; r < rCount; ++r) {
    const double v = g.rows[static_cast<std::size_t>(r)];
    if (r == 0 || r == rCount - 1) {
      const Point3& pole = r == 0 ? g.snout : g.tail;
      for (int j = 0; j < n; ++j)
        for (int c = 0; c < 3; ++c) g.xyz[c](r, j) = pole[c];
      continue;
    }
    const Frame f = frameAt(rails, v);
    if (f.ez.z() <= 0.0)
      throwGeometryError(fmt::format("the dorsal rail passes below the ventral rail near x = {:.1f} mm; the rails must not cross",
                                     f.centre.x()), dorsalRailSource);
    const Hermite w = hermiteAt(stations, v);
    // Beyond the end sections with "maintain height" the width still shrinks with the rails,
    // so that the poles close.
    double widthScale = 1.0;
    if (o.maintainHeight && v < firstStation) widthScale = f.height / sections.heights.front();
    if (o.maintainHeight && v > lastStation) widthScale = f.height / sections.heights.back();
    // Behind the last section the width follows the last sections' trend (TailWidth).
    const double tailWidth = o.tailWidthTrend && v > lastStation ? tail.factor(f.centre, f.height, v > 1.0 - rails.poleBlend()) : 1.0;
    widthScale *= tailWidth;
    // mm of local x at this row: the section's own scale inside, the end section's faded beyond.
    double alongScale = o.maintainHeight ? 1.0 : f.height, reach = 0.0, fade = 1.0;
    if (v < firstStation || v > lastStation) {
      const bool snoutEnd = v < firstStation;
      reach = snoutEnd ? firstReach : lastReach;
      alongScale = o.maintainHeight ? 1.0 : sections.heights[snoutEnd ? 0 : sections.heights.size() - 1];
      fade = reach > 0.0 ? std::min(1.0, (f.centre - (snoutEnd ? g.snout : g.tail)).norm() / reach) : 0.0;
    }
    const auto& shapes = sections.shapes;
    for (int j = 0; j < n; ++j) {
      const Point3 q = blend(w, shapes[w.k].local[j], slopes[w.k][j], shapes[w.k + 1].local[j], slopes[w.k + 1][j]);
      double along = alongScale * q.x();
      if (reach > 0.0) along = std::clamp(along, -0.5 * reach, 0.5 * reach) * fade;  // never past the pole
      const Point3 p = o.maintainHeight
                           ? Point3(f.centre + along * f.ex + widthScale * q.y() * f.ey + f.height * q.z() * f.ez)
                           : Point3(f.centre + along * f.ex + f.height * (tailWidth * q.y() * f.ey + q.z() * f.ez));
      for (int c = 0; c < 3; ++c) g.xyz[c](r, j) = p[c];
    }
  }
  return g;
}

std::vector<double> alongKnots(int spans, const std::vector<double>& stations) {
  std::vector<double> knots = uniformBreaks(spans);
  for (std::size_t k = 1; k < stations.size(); ++k) {
    const double a = stations[k - 1], b = stations[k];
    const auto inside = std::count_if(knots.begin(), knots.end(), [&](double t) { return t > a && t < b; });
    if (inside < 2)
      for (int q = 1; q <= 2; ++q) knots.push_back(a + (b - a) * q / 3.0);
  }
  return sortedDistinct(std::move(knots), 1e-7);
}

GridFit fitSweptGrid(const SweptGrid& grid, const std::vector<double>& stations, const SweepOptions& o) {
  const int n = static_cast<int>(grid.us.size()), rCount = static_cast<int>(grid.rows.size());
  int nu = o.controlPointsAround > 0 ? o.controlPointsAround : 48;
  int nv = o.controlPointsAlong > 0 ? o.controlPointsAlong : 60;
  const bool automatic = o.controlPointsAround <= 0 || o.controlPointsAlong <= 0;
  if (nu < 4 || nv < 4) throwInputError({}, "a surface needs at least 4 control points around and along");
  for (int round = 0;; ++round) {
    nu = std::min(nu, n / 2);
    nv = std::min<int>(nv, rCount / 2);
    // Rebuild takes exactly the asked counts; the automatic fit adds knots between dense sections.
    const TensorFit f =
        fitTensor(grid, nu, automatic ? alongKnots(nv - 3, stations) : alongKnots(nv - 3, {}), resolveThreads(o.threads));
    const GridFit result{makeOccSurface(f.u, f.v, f.poles), nu, f.v.poles, f.errorMm};
    if (!automatic || f.errorMm <= o.toleranceMm) return result;
    // Out of refinements: the closest fit, flagged; whoever asked decides whether that is an error.
    if (round >= o.maxRefinements || (nu >= n / 2 && nv >= rCount / 2)) return result;
    if (f.rowErrorMm > 0.5 * o.toleranceMm) nu = static_cast<int>(std::ceil(nu * 1.4));
    if (f.errorMm - f.rowErrorMm > 0.5 * o.toleranceMm || f.rowErrorMm <= 0.5 * o.toleranceMm)
      nv = static_cast<int>(std::ceil(nv * 1.4));
  }
}

double curveDeviation(const Geom_BSplineSurface& surface, const CompatibleSections& sections, const std::vector<double>& stations,
                      const std::vector<double>& us, const RailPair& rails) {
  double curveMax = 0.0;
  for (std::size_t k = 0; k < sections.shapes.size(); ++k) {
    for (std::size_t j = 0; j < us.size(); j += 4) {
      double u = us[j], v = stations[k];
      curveMax = std::max(curveMax, closestPointOnSurface(surface, sections.shapes[k].faired[j], u, v));
    }
  }
  for (int i = 1; i < 200; ++i) {
    const double v = i / 200.0;
    double u = 0.0, vv = v;
    curveMax = std::max(curveMax, closestPointOnSurface(surface, rails.dorsal(v), u, vv));
    u = 0.5;
    vv = v;
    curveMax = std::max(curveMax, closestPointOnSurface(surface, rails.ventral(v), u, vv));
  }
  return curveMax;
}

// How far the surface reaches past the x span of the faired rails (0 when it stays inside):
// dense samples around and along, densest at the poles where a fold would push it out.
double beyondRails(const Geom_BSplineSurface& surface, const CurveSet& set) {
  double railMin = 1e300, railMax = -1e300;
  for (const FairedCurve* rail : {&set.dorsalRail, &set.ventralRail})
    for (int i = 0; i <= 2000; ++i) {
      const double x = rail->curve->Value(i / 2000.0).X();
      railMin = std::min(railMin, x), railMax = std::max(railMax, x);
    }
  double surfaceMin = 1e300, surfaceMax = -1e300;
  for (int j = 0; j <= 400; ++j) {
    const double t = j / 400.0, v = 0.5 * (1.0 - std::cos(M_PI * t));  // cosine spacing: dense at the poles
    for (int i = 0; i < 64; ++i) {
      const double x = surface.Value(i / 64.0, v).X();
      surfaceMin = std::min(surfaceMin, x), surfaceMax = std::max(surfaceMax, x);
    }
  }
  return std::max({0.0, railMin - surfaceMin, surfaceMax - railMax});
}

}  // namespace detail

BodySurface sweepSurface(const CurveSet& set, const SweepOptions& o) {
  using namespace detail;
  if (set.sections.size() < 2) throwGeometryError("the sweep needs at least 2 sections");
  if (o.samplesAround < 16 || o.samplesAround % 2 != 0) throwInputError({}, "samplesAround must be an even number of at least 16");
  const RailPair rails(set);
  BodySurface result;
  result.stations = rails.stations();
  const CompatibleSections sections = sampleCompatibleSections(set, rails, result.stations, o);
  const SweptGrid grid = buildSweptGrid(rails, sections, result.stations, o, set.dorsalRail.source);
  const GridFit fit = fitSweptGrid(grid, result.stations, o);
  result.surface = fit.surface;
  result.controlPointsAround = fit.controlPointsAround;
  result.controlPointsAlong = fit.controlPointsAlong;
  result.gridFitMaxMm = fit.gridFitMaxMm;
  result.toleranceMm = o.toleranceMm;
  result.curveMaxMm = curveDeviation(*result.surface, sections, result.stations, grid.us, rails);
  result.beyondRailsMm = beyondRails(*result.surface, set);
  if (o.measurePoints) result.raw = measureDeviation(*result.surface, set);
  return result;
}

}  // namespace bodymodel
