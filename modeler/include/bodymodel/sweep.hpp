#pragma once
// Sweep: two rails and many sections into one B-spline surface (what Rhino's Sweep2 did
// in the original workflow), without OpenCASCADE's loft (BRepOffsetAPI_ThruSections drops
// the caps, twists, and pairs sections by arc length).
//
// Pipeline:
//   1. stations: every section sits at the body parameter v_k of its rail contacts; v runs
//      snout -> tail by the rails' mean normalized arc length, mapped monotonically between
//      the contacts so that each section's dorsal and ventral contacts share one v;
//   2. compatible sections: each section is resampled with one common u — u = 0 at its dorsal
//      contact, u = 1/2 at its ventral contact, toward the fish's right, arc length within each
//      half — and snapped onto the rails; then written in the frame of its rail contacts,
//      normalized by their spacing (all axes, or the height only: "maintain height");
//   3. blend: at any v each normalized sample is a monotone (non-overshooting, C1) cubic across
//      the stations; before the first and after the last section the end shape is carried
//      along, scaled with the rail spacing, into the poles;
//   4. fit: one B-spline surface, periodic in u, with poles at v = 0 and 1, least squares on a
//      dense grid of swept points, control points added until it reproduces the grid within the
//      tolerance (or exactly the counts asked for: "rebuild").
#include <Geom_BSplineSurface.hxx>
#include <string>
#include <vector>

#include "bodymodel/curve_model.hpp"

namespace bodymodel {

struct SweepOptions {
  double toleranceMm = 0.05;     // the surface reproduces rails and sections within this
  bool maintainHeight = false;   // scale sections by the rail spacing in height only (width kept, mm)
  bool tailWidthTrend = true;    // behind the last section the width follows the last sections'
                                 // narrowing (docs/sweep.md); false: that section's shape is carried
  int controlPointsAround = 0;   // u control points; 0 = automatic (refined to the tolerance)
  int controlPointsAlong = 0;    // v control points; 0 = automatic (refined to the tolerance)
  int samplesAround = 256;       // swept samples per ring (even)
  double sampleSpacingMm = 0.5;  // swept rings about this far apart along the rails
  int maxRefinements = 6;        // automatic refinement rounds before giving up
  bool measurePoints = true;     // fill BodySurface::raw (every digitized point's distance); the
                                 // pipeline measures them itself, beside the meshes
  int threads = 0;               // the fit's three coordinates at once: N >= 1, or 0 for one per
                                 // hardware thread; the surface does not depend on it
};

// Distance of digitized points to the surface.
struct PointDeviation {
  SourceLocation source;
  std::string curve;
  double distanceMm = 0.0;
};
struct CurveDeviation {
  std::string curve;
  CurveRole role = CurveRole::Unknown;
  std::size_t points = 0;
  double rmsMm = 0.0;
  double maxMm = 0.0;
};
struct SurfaceDeviation {
  std::size_t points = 0;
  double rmsMm = 0.0;
  double maxMm = 0.0;
  std::vector<CurveDeviation> curves;  // dorsal rail, ventral rail, then sections snout -> tail
  std::vector<PointDeviation> worst;   // the largest first, at most 10
  std::vector<PointDeviation> each;    // every point, in the order of `curves` and their points
};

struct BodySurface {
  Handle(Geom_BSplineSurface) surface;  // u ∈ [0,1) periodic, v ∈ [0,1] snout -> tail, body frame, mm
  std::vector<double> stations;         // v of each section, snout -> tail
  int controlPointsAround = 0;
  int controlPointsAlong = 0;
  double gridFitMaxMm = 0.0;            // largest distance of the surface from the swept grid
  double curveMaxMm = 0.0;              // largest distance of the surface from the faired curves
  double toleranceMm = 0.0;             // what the sweep was asked for (SweepOptions::toleranceMm)
  double beyondRailsMm = 0.0;           // how far the surface reaches past the rails' span in x (0: inside)
  SurfaceDeviation raw;                 // the digitized points against the surface

  // The surface reproduces the swept grid and the faired curves within the tolerance. When the
  // automatic refinement runs out first, the closest surface is still returned, flagged here.
  bool withinTolerance() const { return gridFitMaxMm <= toleranceMm && curveMaxMm <= toleranceMm; }
};

// Throws a geometry error (naming the curve's file:line) for sections that would make the
// surface self-intersect, seams that cannot be placed, and rails that cross. A tolerance that
// is not met is no error here: see BodySurface::withinTolerance.
BodySurface sweepSurface(const CurveSet& curves, const SweepOptions& options = {});

// Distance of every kept digitized point of `curves` to `surface` (closest points).
SurfaceDeviation measureDeviation(const Geom_BSplineSurface& surface, const CurveSet& curves);

// Closest point on the surface to p, starting from (u, v). Returns the distance.
double closestPointOnSurface(const Geom_BSplineSurface& surface, const Point3& p, double& u, double& v);

// Distances of many points to one body surface: a coarse grid of surface samples sorted by x
// gives each query its starting (u, v), then closestPointOnSurface refines it.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const Geom_BSplineSurface& surface, int around = 96, int along = 600);
  // Distance from p to the surface; the closest point's parameters when asked.
  double operator()(const Point3& p, double* u = nullptr, double* v = nullptr) const;

 private:
  struct Sample {
    Point3 point;
    double u, v;
  };
  const Geom_BSplineSurface& surface_;
  std::vector<Sample> samples_;  // sorted by x
};

}  // namespace bodymodel
