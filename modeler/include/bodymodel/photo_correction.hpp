#pragma once
// The correction of the digitized curves against a lateral reference photo (the geometry only:
// reading the photo, its grid and its silhouette, and the registration are bodymodel::photo's).
//
// The photo shows the fresh fish before casting; the cast may be bent dorso-ventrally and its
// belly distended. Both show in the lateral silhouette as a change of its dorsal and ventral
// edges: at station x the photo's edges (in the body frame, after registration) lie
// Δd = z_d,photo − z_d,model and Δv = z_v,photo − z_v,model from the model's. The correction
// moves every point at station x in z only, by the quadratic in the height fraction
// w = (z − z_v)/(z_d − z_v) (0 on the ventral rail, 1 on the dorsal one)
//   Δz(w) = Δd + (Δv − Δd)·(1 − w)²,
// which moves the dorsal edge by Δd, the ventral edge by Δv and the midline (w = ½) by
// o = Δd + (Δv − Δd)/4, and scales the section above and below the midline about it: a bend
// (Δd = Δv) moves the section rigidly; a distension (the ventral edge lower) stretches the belly
// most and the back least, as fluid pooling in the belly does. Each point keeps its x and y and
// its source line. (A bent cast's sections are also turned with its axis; the correction does
// not turn them back: the lateral photo shows the edges, not the sections' tilt.)
//
// Δd and Δv are measured every `stepMm` along the body (an edge the photo's outline bridges, a
// segment longer than `maxBridgeMm`, is interpolated from its measured neighbours), smoothed
// along x by a smoothing spline (discrete, second differences: the cubic smoothing spline on a uniform grid) as smooth as it
// can be while it stays within the photo's uncertainty of every measurement, and gated: where a
// smoothed difference is within the uncertainty of the comparison (the photo's, the digitized
// curves' and the registration's placement, held on the head and, on the lateral photo, the trunk's front) none is applied, beyond twice it all of it, in between a smooth
// share.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "bodymodel/curve_model.hpp"

namespace bodymodel {

// The dorsal and ventral edges of a lateral silhouette (body frame x–z, mm) at stations x.
struct LateralEdges {
  std::vector<double> x;        // increasing
  std::vector<double> dorsalZ;  // highest crossing of the outline at x
  std::vector<double> ventralZ; // lowest crossing
};

// The model's lateral outline: the faired dorsal rail snout → tail, then the ventral rail
// tail → snout, projected on x–z (the rails are the lateral silhouette's edges).
std::vector<Eigen::Vector2d> lateralOutline(const CurveSet& curves, int samplesPerRail = 600);

// The edges of a closed x–z outline at the stations; a station the outline does not reach is
// left out (the returned x lists the stations kept).
LateralEdges edgesAt(const std::vector<Eigen::Vector2d>& outline, const std::vector<double>& stations);

struct CorrectionOptions {
  double photoToleranceMm = 0.1;   // the photo's uncertainty: the smoothing spline keeps within it
  double curveToleranceMm = 0.2;   // the digitized curves' (the digitizer's accuracy): a difference within
                                   // hypot(photo, curves) of zero is not applied
  // The registration holds the photo's placement on the head (the model's dorsal edge from
  // anchorStart to anchorEnd): its tilt is known to within the digitized points' noise there,
  // an uncertainty that grows with the distance from the head and is added to the gate's.
  double anchorStartFraction = 0.03, anchorEndFraction = 0.25;  // of the body length (the pipeline holds
                                                                 // the lateral photo to 0.40: the trunk's front)
  double gaugeSigmas = 2.0;        // the placement's uncertainty counted at this many standard errors
  double stepMm = 1.0;             // spacing of the measured stations along the body
  double maxBridgeMm = 2.0;        // a photo edge on a segment longer than this is not measured: the silhouette
                                   // bridges the points it leaves out on a grid line (a chord this long on an edge
                                   // of radius >= 50 mm is within 0.01 mm of it)
  double endMarginFraction = 0.03; // not measured within this fraction of the length of either tip (the
                                   // outline turns across x there): the snout end holds the first
                                   // measured value, the tail end continues the last 5 % linearly
};

// The correction at one station (mm; scales are ratios, 1 = unchanged).
struct CorrectionStation {
  double xMm = 0.0;
  double modelDorsalZ = 0.0, modelVentralZ = 0.0;  // the model's edges
  double measuredDorsalMm = 0.0;   // photo − model, as measured (0 where not measured)
  double measuredVentralMm = 0.0;
  double dorsalMm = 0.0;           // Δd, Δv as applied: smoothed and gated
  double ventralMm = 0.0;
  double midlineOffsetMm = 0.0;    // o: the midline's move (+ dorsal)
  double scaleAbove = 1.0;         // the section's height above the midline, after / before
  double scaleBelow = 1.0;         // ... below it
  double toleranceMm = 0.0;        // the gate's tolerance here: differences within it are not applied
  bool measured = false;           // inside the measured span
  bool applied = false;            // some of the correction applied here
};

struct CurveCorrection {
  double photoToleranceMm = 0.0;   // the smoothing's tolerance
  double toleranceMm = 0.0;        // the gate's at the head: hypot(photo, curves); it grows along the body
                                   // with the placement's tilt uncertainty (CorrectionStation::toleranceMm)
  double tiltUncertainty = 0.0;    // the placement's tilt, radians (gaugeSigmas standard errors)
  double stepMm = 1.0;
  std::vector<CorrectionStation> profile;  // every stepMm from 0 to the body length: what is applied
  double maxMoveMm = 0.0;                  // the largest |Δd|, |Δv| applied
  bool any() const { return maxMoveMm > 0.0; }

  // The correction at station x (interpolated along the profile).
  CorrectionStation at(double x) const;
  // A body-frame point moved by the correction.
  Point3 apply(const Point3& p) const;
};

// The correction that takes the model's edges to the photo's (both body frame, mm).
CurveCorrection computeCorrection(const CurveSet& curves, const std::vector<Eigen::Vector2d>& photoOutline,
                                  const CorrectionOptions& options = {});

// Moves every point of the rails and sections, their faired curves (their poles) and the
// sections' rail contacts by the correction; names, roles and source lines stay.
void applyCorrection(CurveSet& curves, const CurveCorrection& correction);

// The smoothing spline: the values f minimizing Σ(Δ²f)² subject to |f − y| <= tolerance at
// every sample (uniform spacing), found as the penalized fit with the largest weight on
// smoothness that keeps within it.
std::vector<double> smoothWithin(const std::vector<double>& y, double tolerance);

// What the pipeline keeps of a correction against a photo.
struct PhotoCorrection {
  std::string photo;                 // the file
  double registrationScale = 1.0;    // photo mm per model mm
  double registrationRmsMm = 0.0;    // photo outline to the model's, after registration (trimmed)
  Eigen::Matrix3d gridToBody = Eigen::Matrix3d::Identity();  // the registration: grid mm → body (x, z) mm (homogeneous)
  double mirroredRmsMm = 0.0;        // the same for the mirrored photo (larger: the photo is not mirrored)
  double photoLengthMm = 0.0;        // the fish's length on the photo
  double calibrationRmsMm = 0.0;     // the grid's residual
  double silhouetteAccuracyMm = 0.0; // the outline's stated accuracy
  bool applied = true;               // false: photos.correct = false, measured only
  std::optional<double> cameraHeightMm;  // set: the outline was corrected for parallax (photos.camera_height_mm)
  double liftMm = 0.0;               // with it: the fish's lift above the grid
  std::string figurePng;             // correction.png: the photo with the model's outline before and after
  CurveCorrection correction;
  std::vector<CorrectionStation> table;  // at the sections' stations
};

}  // namespace bodymodel
