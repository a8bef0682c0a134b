#pragma once
// An operator with a stylus, simulated on any closed truth body (truth_bodies.hpp): each seed
// draws one session the way a different person would trace the same cast. What varies:
//  - the number of sections (minSections..maxSections, fewer when the body is too short for
//    them at minSpacingMm), the first and the last station (fractions of the length), and the
//    spacing between them (random intervals, denser toward the head or not);
//  - each section's cut: a plane tilted up to maxTiltDeg about a random axis, wobbling up to
//    maxWobbleMm along its normal (2nd and 3rd harmonics around the ring); tilt and wobble are
//    held under 0.3 of the gap to the neighbouring stations so that sections never cross, as
//    a person's do not;
//  - where each loop starts (anywhere around) and which way it goes, and which way each rail
//    runs (snout → tail or back);
//  - the point spacing of each curve (a base spacing in pointSpacingMm, each step ±25 %; at least
//    10 points per loop, and a point on each rail crossing), the noise per coordinate, the
//    units of the file (mm or inches) and the pose of the cast in the digitizer's frame.
// The rails are the body's mid-sagittal outline (the cut y = 0) from the snout tip to the tail
// tip, both ends included. Curves are named "dorsal rail", "ventral rail", "section K" (K from
// the snout) and listed rails first, then sections snout → tail.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/mesh.hpp"

namespace bodymodel {

struct OperatorStyle {
  int minSections = 8;                 // sections per session, drawn uniformly
  int maxSections = 25;
  double minSpacingMm = 2.0;           // no two stations closer than this
  double firstStationMin = 0.02;       // first station, as a fraction of the body length
  double firstStationMax = 0.08;
  double lastStationMin = 0.65;        // last station, as a fraction of the body length
  double lastStationMax = 0.90;
  double maxTiltDeg = 3.0;             // section planes tilt up to this about a random axis
  double maxWobbleMm = 0.3;            // ... and wobble up to this along their normal
  double minPointSpacingMm = 1.0;      // each curve's base point spacing is drawn from this range
  double maxPointSpacingMm = 4.0;
  double noisePerAxisMm = 0.1;         // Gaussian sigma of each digitizer coordinate
  double inchesChance = 0.25;          // share of sessions whose file is in inches
  bool randomDirections = true;        // rails and loops traced either way; false: snout → tail, toward +y
  bool randomLoopStarts = true;        // loops start anywhere around; false: at the dorsal edge
  bool clickRailCrossings = true;      // each loop gets a point where it crosses each rail (the rails
                                       // are drawn on the cast, and a person clicks on them)
};

struct OperatorSession {
  DigitizedSession session;            // digitizer frame, in file units (not rounded)
  std::string units = "mm";            // "mm" or "in"
  double mmPerFileUnit = 1.0;          // 1 or 25.4
  Eigen::Isometry3d bodyToDigitizer = Eigen::Isometry3d::Identity();  // truth body frame → digitizer, mm
  std::vector<double> stationsMm;      // the sections' nominal stations, snout → tail
  double bodyLengthMm = 0.0;           // the truth's extent along x
  std::string summary;                 // what was drawn, one line (for a failing test's message)
};

// Throws a Geometry error when the truth mesh is empty or a station cut finds no loop.
OperatorSession digitizeLikeAnOperator(const Mesh& truth, std::uint64_t seed, const OperatorStyle& style = {});

// The closed loops where the values (one per vertex) change sign across the mesh's edges
// (quads split along their a–c diagonal), each as points interpolated on the edges.
std::vector<std::vector<Point3>> levelSetLoops(const Mesh& mesh, const std::vector<double>& values);

}  // namespace bodymodel
