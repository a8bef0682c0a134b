#pragma once
// A simulated MicroScribe session of a cast of the truth body (parametric_body.hpp), with the
// ground truth a test or the correction stage needs.
//
// How the cast is traced (a person with a stylus):
//  - the two rails run from the snout tip to the tail tip (both end points included), points
//    every 1.3–3.7 mm of arc length (uniform, irregular); each rail's direction is seeded when
//    randomDirections is on, else snout → tail;
//  - `sectionCount` sections at stations from shapeStartMm (3 mm) to shapeEndMm (105 mm), denser
//    at the head: station k = X(k/(n−1)) for one fixed map X whose interval density grows
//    smoothly (1 − exp(−s/τ)) from the head to the tail end, so 15 sections get intervals of
//    about 3.0 mm (head) to 9.5 mm (x ≈ 100); n sections get the same spacing pattern scaled by
//    14/(n−1) (2 sections: one 102 mm interval; 60 sections: about 0.7–2.3 mm); interior
//    stations are jittered by ±0.2·min(1, 14/(n−1)) mm;
//  - each section is NOT planar: its x wobbles around the ring (2nd and 3rd harmonics plus a tilt,
//    peak |Δx| 0.7–1.0 mm, scaled down by 0.3 × the nearest station interval when that is
//    under 3.3 mm so that neighbours never cross); it is traced as one closed loop that starts within ±2 mm of the
//    dorsal rail, goes toward +y or −y (seeded, or +y when randomDirections is off), points every
//    1.3–3.7 mm of arc, and stops 1.3–3.7 mm short of the first point (which is not repeated);
//  - the cast may be distorted (bendMm, distension), then mounted at a random pose (uniform
//    rotation, translation 200–400 mm from the digitizer origin), and every point gets noise.
//
// Noise model: noiseMm is the 3-D RMS of the position error, i.e. each digitizer-frame axis
// gets independent Gaussian noise with sigma = noiseMm / sqrt(3).
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/simulate/parametric_body.hpp"

namespace bodymodel {

struct SimulateOptions {
  std::uint64_t seed = 1;       // one seed drives every random choice (independent streams)
  int sectionCount = 15;        // 2..60 sections between shapeStartMm and shapeEndMm
  double noiseMm = 0.2;         // 3-D RMS position error; per-axis sigma = noiseMm / sqrt(3); >= 0
  std::string units = "mm";     // file units: "mm" or "in"
  bool labelled = true;         // file has "dorsal rail", "ventral rail", "section K" label lines
  bool shuffleCurves = false;   // false: rails, then sections snout → tail; true: seeded random order
  bool randomDirections = true; // rails and section loops traced in seeded directions
  std::string species = "albifrons";  // the truth body: albifrons, eel or stout (truth_bodies.hpp)
  double bendMm = 0.0;          // smooth dorso-ventral trunk bend of the cast: tail tip moves by this (+ = dorsal)
  double lateralBendMm = 0.0;   // smooth lateral trunk bend of the cast: tail tip moves by this (+ = the fish's right)
  double distension = 0.0;      // abdominal distension: belly drops by this fraction of h over x 0.13–0.32 L
  double widthChange = 0.0;     // the cast's width changed: |y| scaled by 1 + this at the peak of a bump over x 0.13–0.58 L
                                // (−0.3..0.3; a cast squeezed flat or swollen sideways)
};

// The body of a species name (albifrons, eel, stout); an Input error names the valid ones.
BodyParameters speciesParameters(const std::string& species);

// Throws an Input error when an option is out of range (names the option and the valid range).
void validate(const SimulateOptions& options);

// The ground truth behind one traced curve, in the order of session.curves.
struct SimulatedCurveTruth {
  CurveRole role = CurveRole::Unknown;  // DorsalRail, VentralRail or Section
  int sectionIndex = -1;                // 0-based from the snout (sections only)
  double stationMm = 0.0;               // nominal section station x (sections only)
  bool reversed = false;                // rails: traced tail → snout; sections: traced toward −y
  std::vector<Point3> body;             // the noiseless points on the undistorted truth body (body frame, mm)
  std::vector<Point3> cast;             // the noiseless points on the (possibly distorted) cast (body frame, mm)
};

struct SimulatedCast {
  SimulateOptions options;
  BodyParameters body;                  // the species parameters used
  DigitizedSession session;             // digitizer frame, in file units (options.units), not rounded
  Eigen::Isometry3d bodyToDigitizer = Eigen::Isometry3d::Identity();  // mm → mm
  double mmPerFileUnit = 1.0;           // 1 for "mm", 25.4 for "in"
  std::vector<double> stationsMm;       // nominal section stations, snout → tail
  std::vector<SimulatedCurveTruth> truth;  // parallel to session.curves
};

SimulatedCast simulateCast(const SimulateOptions& options = {});

// The cast distortions as a map of body-frame points (identity when all are 0), defined
// relative to the body length L (for the 190 mm albifrons: x 25, 60 and 50 mm): the distension
// pushes the ventral half down (weight (1 − w)², bump C2 on x ∈ [25/190 L, 60/190 L]); the bend
// rotates each station about the body axis point at height 0 so the axis follows
// z = bendMm·((x − x0)/(L − x0))³ past x0 = 50/190 L (the tail tip moves by exactly bendMm);
// the lateral bend does the same in y (about the axis point at y = 0); the width change scales
// y by 1 + widthChange·(4s(1 − s))³, s = (x − 25/190 L)/(85/190 L) in [0, 1] (C2), before the bends.
Point3 distortCast(const ParametricBody& body, const Point3& p, double bendMm, double distension, double lateralBendMm = 0.0,
                   double widthChange = 0.0);

// A body-frame point back from digitizer coordinates in file units.
Point3 digitizerToBody(const SimulatedCast& cast, const Point3& digitizerPoint);

}  // namespace bodymodel
