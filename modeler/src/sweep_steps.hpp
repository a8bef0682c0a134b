#pragma once
// The steps of sweepSurface, one function or class each, so that tests can run them one at a
// time (internal to the modeler). sweepSurface runs them in this order (sweep.hpp says why):
//   1. RailPair: the station v_k of every section and v -> a point on each rail;
//   2. sampleCompatibleSections: every section resampled at the common u, in its rail frame;
//   3. buildSweptGrid: rings along v, each the monotone blend of the sections, poles at the ends;
//   4. fitSweptGrid: the least-squares tensor B-spline, refined until it reproduces the grid;
//   5. curveDeviation: how closely the surface honours the faired sections and rails.
// Geometry errors name the section (or rail) and its file:line.
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/sweep.hpp"

namespace bodymodel::detail {

// Arc length along a curve's parameter path t(τ) = t0 + τ·span, τ ∈ [0,1], by dense chords.
class CurvePathLength {
 public:
  CurvePathLength(const Geom_BSplineCurve& curve, double t0, double span, int samples);
  double length() const { return table_.length(); }
  // Curve parameter at arc length s from the start.
  double parameterAt(double s) const { return t0_ + span_ * table_.parameterAt(s); }
  // Arc length at path fraction τ.
  double lengthAtFraction(double tau) const { return table_.lengthAt(tau); }

 private:
  double t0_, span_;
  ArcLengthTable table_;
};

// Step 1. v -> points on both rails: each rail is walked by arc length, and the two walks are
// tied together at every section's contacts (monotone cubics from v to each rail's arc
// fraction), so that a section's two contacts share one v. Over the first and last 3 mm the
// rails are pulled together so that both poles are single points. Throws when two sections
// meet the rails in different orders.
class RailPair {
 public:
  explicit RailPair(const CurveSet& set);
  // v of each section (without the two ends), snout -> tail.
  std::vector<double> stations() const { return {v_.begin() + 1, v_.end() - 1}; }
  Point3 dorsal(double v) const { return rawDorsal(v) - endPull(v, dorsalEnds_); }
  Point3 ventral(double v) const { return rawVentral(v) - endPull(v, ventralEnds_); }
  double meanLength() const { return 0.5 * (dorsalLength_.length() + ventralLength_.length()); }
  // The v span at each end over which the rails are pulled onto the tips.
  double poleBlend() const { return closeLength_; }

 private:
  static constexpr double kPoleBlendMm = 6.0;  // rails are pulled onto the frame's tips over this length at each end
  Point3 rawDorsal(double v) const;
  Point3 rawVentral(double v) const;
  Point3 endPull(double v, const std::array<Point3, 2>& ends) const;

  const Geom_BSplineCurve& dorsal_;
  const Geom_BSplineCurve& ventral_;
  CurvePathLength dorsalLength_, ventralLength_;
  std::vector<double> v_, aD_, aV_, mD_, mV_;  // v and arc fractions at snout, sections, tail; slopes
  std::array<Point3, 2> dorsalEnds_, ventralEnds_;
  double closeLength_ = 0.0;
};

// The frame of the rail contacts at v: centre between them, e_z from the ventral to the dorsal
// point, e_x along the midline made orthogonal to e_z, e_y = e_z × e_x (toward the right).
struct Frame {
  Point3 centre, ex, ey, ez;
  double height = 0.0;  // distance between the rail points
};
Frame frameAt(const RailPair& rails, double v);

// A section resampled at the common u and written in its rail frame.
struct SectionShape {
  std::vector<Point3> local;   // normalized samples at u_j = j/N
  std::vector<Point3> body;    // the same samples in the body frame (snapped to the rails)
  std::vector<Point3> faired;  // the samples on the faired section, before snapping
};

// One section: `samples` (even) points, u = 0 at its dorsal contact and u = 1/2 at its ventral
// one, toward +y, equal arc length within each half; snapped onto the rail points at its
// station; normalized by the rail spacing (all axes, or with maintainHeight the height only).
// Samples that step back around the centre by at most microFoldMm (a sharp keel beside its rail
// contact) are moved onto the ray they fell behind. Throws when the seam cannot be placed or the
// section is not star-shaped around the centre.
SectionShape sampleSection(const FairedCurve& s, const Frame& f, const Point3& dorsalPoint, const Point3& ventralPoint,
                           int samples, bool maintainHeight, double microFoldMm);

// At a sharp keel the rail contact sits a few µm beside the section's turn, and the samples just
// past it step back around the centre by as much (archerfish sessions: 2-41 µm at ventral keels
// 1-13 mm wide and up to 29 mm tall, the fairing's wiggle within the points' 0.2 mm scatter). A
// step back of at most `microFoldMm` (the surface's tolerance: no finer than the surface
// reproduces) is moved onto the ray it fell behind, keeping its
// distance from the centre (the body-frame samples are left as they are: they differ by at most
// that); a larger one is a fold (checkStarShaped). `mmY`, `mmZ`: mm per local unit across and up.
void straightenMicroFolds(std::vector<Point3>& local, double mmY, double mmZ, double microFoldMm);

// Step 2: every section at its station.
struct CompatibleSections {
  std::vector<SectionShape> shapes;  // snout -> tail
  std::vector<double> heights;       // rail spacing at each section
};
CompatibleSections sampleCompatibleSections(const CurveSet& set, const RailPair& rails, const std::vector<double>& stations,
                                            const SweepOptions& options);

// Behind the last section the rails give the tail's height but nothing gives its width. A
// careful modeller follows the last sections: the trend of their width-to-height ratio along
// the body (over at least half the distance to the tip) is carried on toward the tip (a
// narrowing trend only: a widening one is not extrapolated), so that a tail that stays tall as
// it thins into a fin blade is not swept at the trunk's ratio. The factor on the carried width
// never grows toward the tip; the two sides of a thin tail stay at least
// kMinHalfWidthTolerances surface tolerances from its mid-plane, so that a fit within the
// tolerance cannot cross them; where the rails close at the tip, the width closes with them as
// before (the factor returns to 1 with the rail spacing, so that the last rings nest).
// SweepOptions::tailWidthTrend = false carries the last section's shape instead.
struct TailWidth {
  static constexpr double kMinHalfWidthTolerances = 4.0;
  // At most this much narrower than the carried shape: the trend of two sections is a guess
  // that must not run away (a cast's own width change over its trunk reads as a trend), and
  // where the rails close (below) the rings nest only for f0 >= 1/2.
  static constexpr double kMinFactor = 0.75;
  // A trend is followed only when the ratio falls by more than this share over its baseline.
  static constexpr double kMinTrend = 0.10;
  // ... and only behind a last section at most this share of the rails' length from the tip: a
  // trend seen at mid body says little of a tail half a body away (a knifefish's, 85 mm of 190,
  // was pinched, and its top photo no longer registered at scale 1).
  static constexpr double kMaxTrendReach = 0.4;
  Point3 lastCentre = Point3::Zero();  // the last section's rail centre
  Point3 towardTip = Point3::UnitX();   // unit vector from there to the tail pole
  double reachMm = 0.0;                 // distance from there to the tail pole
  double lastWidthMm = 0.0;             // the last section's width across its rail frame (e_y)
  double lastHeightMm = 0.0;            // its rail spacing
  double ratioSlope = 0.0;              // change of width/height per mm toward the tip (<= 0)
  double minWidthMm = 0.0;              // the tail never narrower than this (2 × kMinHalfWidthTolerances × the tolerance)
  double smallestFactor = 1.0;          // the smallest factor so far (it never grows again)
  double closingHeightMm = 0.0;         // rail spacing and factor where the rails began to close
  double closingFactor = 1.0;
  // The factor (<= 1) on the carried section's width at the next ring behind the last section
  // (rings in order toward the tail), with this rail centre and spacing. `closing`: the ring is
  // where the rails are pulled onto the tail tip (RailPair::poleBlend); there the factor returns
  // to 1 with the rail spacing (1 - (1 - f0) h / h0), so that the rings still nest and the tip
  // closes as it did without the taper: at a blunt tip the surface can fold a little past the
  // tip (beyond_rails), and with its two sides brought closer there the print mesh crossed
  // itself (archerfish sessions 15, 26 and 33 of the property tests, with tapers to the tip).
  double factor(const Point3& centre, double heightMm, bool closing = false);
};
TailWidth tailWidth(const CompatibleSections& sections, const std::vector<double>& stations, const RailPair& rails,
                    const Point3& tail, const SweepOptions& options);

// Rows of the swept grid: v about sampleSpacingMm apart along the rails (at least 40 intervals),
// one exactly at every station and 11 more inside every interval between stations.
std::vector<double> sweptRows(double meanRailLengthMm, const std::vector<double>& stations, double sampleSpacingMm);

// Step 3: the swept points, ring r at rows[r], sample j at u = j/N; the first and last rings
// collapse to the snout and tail poles. Throws when the rails cross.
struct SweptGrid {
  std::vector<double> rows;          // v of each ring
  std::vector<double> us;            // u of each sample around
  std::array<Eigen::MatrixXd, 3> xyz;  // coordinate c of ring r, sample j: xyz[c](r, j)
  Point3 snout, tail;
};
SweptGrid buildSweptGrid(const RailPair& rails, const CompatibleSections& sections, const std::vector<double>& stations,
                         const SweepOptions& options, const SourceLocation& dorsalRailSource);

// Breaks along the body: `spans` uniform spans, plus enough knots inside every interval between
// two stations that each section can be reproduced on its own (dense sections at the head
// would otherwise share spans).
std::vector<double> alongKnots(int spans, const std::vector<double>& stations);

// Step 4: a cubic tensor B-spline, periodic uniform in u, clamped in v on alongKnots, its first
// and last pole rows fixed to the poles, least squares on the grid (rows, then columns). With
// automatic counts, control points grow by 1.4× until it reproduces the grid within the
// tolerance (throws when refinement runs out); otherwise exactly the counts asked for.
struct GridFit {
  Handle(Geom_BSplineSurface) surface;
  int controlPointsAround = 0;
  int controlPointsAlong = 0;
  double gridFitMaxMm = 0.0;  // largest distance from the grid
};
GridFit fitSweptGrid(const SweptGrid& grid, const std::vector<double>& stations, const SweepOptions& options);

// Step 5: the largest distance from the surface of every fourth faired section sample and of
// 199 points along each rail.
double curveDeviation(const Geom_BSplineSurface& surface, const CompatibleSections& sections, const std::vector<double>& stations,
                      const std::vector<double>& us, const RailPair& rails);

}  // namespace bodymodel::detail
