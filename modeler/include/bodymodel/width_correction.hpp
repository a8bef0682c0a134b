#pragma once
// The correction of the digitized curves against a top (dorsal) reference photo: the lateral
// bend and the width (the geometry only: reading the photo, its grid and silhouette, and the
// registration are bodymodel::photo's; photo_correction.hpp is the lateral photo's).
//
// The photo shows the fresh fish from above; the cast may be bent sideways and squeezed or
// swollen in width. Both show in the top silhouette as a change of its right and left edges: at
// station x the photo's edges (body frame, after registration) lie Δr = y_r,photo − y_r,model and
// Δl = y_l,photo − y_l,model from the model's, where the model's edges are its dorsal projection
// (dorsalProjection: the top view of the sections as the sweep blends them, the widest |y| along
// x). The midline c(x) (half-way between the model's edges, smoothed) moves by
// o = Δr + (Δl − Δr)/2 (to first order), and the width about it is scaled by
// k = 1 + (Δr − Δl)/(y_r − y_l), which takes both edges exactly to the photo's.
//
// A laterally bent cast's sections are also turned with its axis (in x–y, by the bend's slope).
// The correction works in the midline's own coordinates: a point is written as its foot s on the
// model's midline and its distance η across it, along the midline's normal (lean β = atan c′);
// it goes to the corrected midline's point at s plus k·η along the corrected midline's normal
// (β′ = atan(c′ + o′)). So each section moves with its station's midline offset, is turned back
// about its midline point by β′ − β ≈ atan(o′), and is scaled in width; its shape, its x spread
// along the midline, every point's z and its source line are kept. Where o = 0 and k = 1, the
// map is the identity.
//
// Δr and Δl are measured, smoothed (smoothWithin) and gated exactly as the lateral correction
// measures Δd and Δv (CorrectionOptions: the same tolerances, the same end margins, the same
// placement uncertainty held on the head, here from the points of both rails, which carry the
// midline over the head).
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/photo_correction.hpp"
#include "bodymodel/sweep.hpp"

namespace bodymodel {

// The model's dorsal projection: a closed x–y outline, the right side (+y, the widest point of
// each ring of the swept sections) snout → tail, then the left side tail → snout. The sweep's
// rings are those of sweepSurface with `sweep` (its sampling options only).
std::vector<Eigen::Vector2d> dorsalProjection(const CurveSet& curves, const SweepOptions& sweep = {});

// The projection without the tail where it is narrower than `minWidthMm` (a photo's silhouette
// loses a tail thinner than its grid lines' opening: the registration compares like with like).
// Its x extent is the returned outline's largest x.
std::vector<Eigen::Vector2d> withoutNarrowTail(const std::vector<Eigen::Vector2d>& projection, double minWidthMm);

// The height of the model's widest point above its ventral edge along x (for the top photo's
// parallax: the outline seen from above lies that high above the grid), every `stepMm`.
struct WidestHeights {
  std::vector<double> xMm, heightMm;
};
WidestHeights widestPointHeights(const CurveSet& curves, const SweepOptions& sweep = {}, double stepMm = 2.0);

// The correction at one station (mm; the scale is a ratio, 1 = unchanged).
struct WidthStation {
  double xMm = 0.0;
  double modelRightY = 0.0, modelLeftY = 0.0;  // the model's edges (right: +y)
  double measuredRightMm = 0.0;   // photo − model, as measured (0 where not measured)
  double measuredLeftMm = 0.0;
  double rightMm = 0.0;           // Δr, Δl as applied: smoothed and gated
  double leftMm = 0.0;
  double midlineMm = 0.0;         // c: the model's midline (smoothed), y
  double midlineOffsetMm = 0.0;   // o: the midline's move in y (+: toward the fish's right)
  double widthScale = 1.0;        // k: the width after / before
  double leanDeg = 0.0;           // β: the model's midline direction in x–y
  double tiltDeg = 0.0;           // β′ − β: the section's turn about z (+: toward +y as x grows)
  double toleranceMm = 0.0;       // the gate's tolerance here
  bool measured = false;          // inside the measured span
  bool applied = false;           // some of the correction applied here
};

struct WidthCorrection {
  double photoToleranceMm = 0.0;  // the smoothing's tolerance
  double toleranceMm = 0.0;       // the gate's at the head: hypot(photo, curves); grows along the body
  double tiltUncertainty = 0.0;   // the placement's tilt, radians (gaugeSigmas standard errors)
  double stepMm = 1.0;
  std::vector<WidthStation> profile;  // every stepMm from 0 to the body length
  double maxMoveMm = 0.0;             // the largest |Δr|, |Δl| applied
  double maxTiltDeg = 0.0;            // the largest |β′ − β|
  bool any() const { return maxMoveMm > 0.0; }

  // The correction at station x (interpolated along the profile).
  WidthStation at(double x) const;
  // A body-frame point moved by the correction (z kept).
  Point3 apply(const Point3& p) const;
};

// The correction that takes the model's dorsal projection to the photo's top outline (both body
// frame x–y, mm). `sweep`: as for dorsalProjection. Measured from endMarginFraction of the
// length to the smaller of (1 − endMarginFraction) of it and `measureToMm` (a photo that loses
// the thin tail is measured only where it shows it), continued beyond as the tail end is.
WidthCorrection computeWidthCorrection(const CurveSet& curves, const std::vector<Eigen::Vector2d>& photoOutline,
                                       const CorrectionOptions& options = {}, const SweepOptions& sweep = {},
                                       double measureToMm = std::numeric_limits<double>::infinity());

// Moves every point of the rails and sections, their faired curves (their poles), the sections'
// rail contacts and the tips by the correction; names, roles and source lines stay.
void applyWidthCorrection(CurveSet& curves, const WidthCorrection& correction);

// What the pipeline keeps of a correction against the top photo.
struct DorsalPhotoCorrection {
  std::string photo;                 // the file
  double registrationScale = 1.0;    // photo mm per model mm
  double registrationRmsMm = 0.0;    // photo outline to the model's, after registration (trimmed)
  double mirroredRmsMm = 0.0;        // the same for the mirrored photo (about the same: a fish is symmetric)
  double photoLengthMm = 0.0;        // the fish's length on the photo
  double calibrationRmsMm = 0.0;     // the grid's residual
  double silhouetteAccuracyMm = 0.0; // the outline's stated accuracy
  bool applied = true;               // false: photos.correct = false, measured only
  std::optional<double> cameraHeightMm;  // set: the outline was corrected for parallax
  double liftMm = 0.0;
  std::string figurePng;             // correction-dorsal.png: the photo with the model's top outline before and after
  WidthCorrection correction;
  std::vector<WidthStation> table;   // at the sections' stations
};

}  // namespace bodymodel
