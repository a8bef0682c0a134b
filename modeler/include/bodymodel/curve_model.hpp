#pragma once
// The curve model: from a digitized session to named, cleaned, faired curves in the
// body frame, ready for the sweep.
//
// Pipeline (each step a function of its own, see curve_cleaning.hpp and body_frame.hpp):
//   1. clean every curve: drop duplicate points and stylus slips, with a warning each;
//   2. classify: roles from names, else from shape (closed = section, open = rail);
//   3. pick the dorsal rail: by name, else by the `up` axis, else the first open curve;
//   4. find the body frame (snout tip, body axis, dorsal direction) from the rails;
//   5. fair every curve in the body frame (open B-splines for rails, periodic for sections);
//   6. place each section on the rails and check it: contact gaps, order, no crossings.
#include <Geom_BSplineCurve.hxx>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/plausibility.hpp"
#include "bodymodel/curve_fit.hpp"

namespace bodymodel {

enum class SnoutEnd {
  Auto,       // the end nearer the tallest part of the body (true of fish)
  RailStart,  // where the rails' first points are
  RailEnd,    // where the rails' last points are
};

struct CurveModelOptions {
  double digitizerToleranceMm = 0.2;  // the digitizer's accuracy; fairing RMS must stay within it
  double duplicateDistanceMm = 0.02;  // consecutive points closer than this are one point
  double slipDistanceMm = 2.0;        // a point this far off the curve faired through the other points
                                      // is a stylus slip (a section's points on a rail never are)
  double closedGapFraction = 0.2;     // an unnamed curve is closed when its end gap < this × its length
  double railContactMm = 1.0;         // every section's trace must pass this close to both rails
                                      // (plus half its point spacing there: a sparse trace of a
                                      // sharp edge cannot get closer)
  std::size_t minSectionPoints = 5;   // fewer cannot describe a cross-section
  std::optional<Eigen::Vector3d> up;  // digitizer-frame direction that points dorsal; empty: the
                                      // first open curve is the dorsal rail
  SnoutEnd snout = SnoutEnd::Auto;
  std::map<std::string, CurveRole> roles;  // curve name -> role, overriding names and shapes
  std::map<std::string, SourceLocation> roleSources;  // where each of `roles` was set, for errors
  // The unit the files were declared in and where (a recipe line; empty: the session's first
  // file), for the plausibility of the body length, checked as soon as the rails give it.
  std::string units = "mm";
  SourceLocation unitsSource;
  PlausibilityOptions plausibility;
  int threads = 0;                    // curves faired at once: N >= 1, or 0 for one per hardware
                                      // thread; the result does not depend on it
  CurveFitOptions fit;
};

// Where a section meets one rail.
struct RailContact {
  double gapMm = 0.0;          // closest distance between the faired section and the faired rail
  double traceGapMm = 0.0;     // distance from the rail crossing to the polyline of the section's points
  double spacingMm = 0.0;      // length of that polyline's segment nearest the rail crossing
  double sectionParameter = 0; // on the section's periodic curve, [0,1)
  double railParameter = 0;    // on the rail's curve, [0,1]
  Point3 point = Point3::Zero();  // on the rail, body frame
};

struct FairedCurve {
  std::string name;                 // label, or a generated one ("curve 3") when unnamed
  CurveRole role = CurveRole::Unknown;
  SourceLocation source;            // label line or first point
  std::vector<DigitizedPoint> points;  // cleaned, body frame, mm
  Handle(Geom_BSplineCurve) curve;  // faired, body frame
  double lengthMm = 0.0;            // of the faired curve
  double closureGapMm = 0.0;        // distance between the first and last raw points
  double fairRmsMm = 0.0;           // RMS distance of the points to the faired curve
  double fairMaxMm = 0.0;
  SourceLocation worstPoint;        // the point farthest from the faired curve
  // Sections only:
  RailContact dorsal, ventral;
  double stationMm = 0.0;           // x of the section, mean of its two rail contacts
};

struct CurveSet {
  FairedCurve dorsalRail, ventralRail;
  std::vector<FairedCurve> sections;  // snout -> tail
  Eigen::Isometry3d digitizerToBody = Eigen::Isometry3d::Identity();  // mm -> mm
  double bodyLengthMm = 0.0;          // snout tip to tail tip
  // Where the sweep's poles sit, from the frame's tips (0, 0, 0) and (bodyLengthMm, 0, 0): zero
  // unless a correction against a photo moved the tips (photo_correction.hpp).
  Point3 snoutTipShift = Point3::Zero(), tailTipShift = Point3::Zero();
  Warnings warnings;
};

// Runs the whole curve model. Input and geometry errors name the offending file:line.
CurveSet buildCurveSet(const DigitizedSession& session, const CurveModelOptions& options = {});

}  // namespace bodymodel
