#pragma once
// Steps the corrections against the lateral and the top photo share (photo_correction.cpp,
// width_correction.cpp): the photo's edges against the model's at stations along the body, the
// line a bend continues along past the measured span, and the uncertainty of the photo's
// placement held on the head. Private to the modeler.
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <vector>

#include "bodymodel/photo_correction.hpp"

namespace bodymodel::detail {

// A correction's station at x, interpolated along its profile (every `step` from its first
// station; held past either end) by `lerp(a, b, t, x)`.
template <class Station, class Lerp>
Station stationAt(const std::vector<Station>& profile, double step, double x, Lerp lerp) {
  if (profile.empty()) return {};
  if (x <= profile.front().xMm) return lerp(profile.front(), profile.front(), 0.0, x);
  if (x >= profile.back().xMm) return lerp(profile.back(), profile.back(), 0.0, x);
  const double s = (x - profile.front().xMm) / step;
  const std::size_t i = std::min(static_cast<std::size_t>(s), profile.size() - 2);
  return lerp(profile[i], profile[i + 1], std::clamp((x - profile[i].xMm) / (profile[i + 1].xMm - profile[i].xMm), 0.0, 1.0), x);
}

// Stations every `step` from 0 to L (the last one at L).
std::vector<double> correctionStations(double L, double step);

// The photo's edges against the model's (photo − model; "upper" the larger coordinate of an
// edgesAt pair, "lower" the smaller) at the stations within [first, last] that both outlines
// reach, each smoothed within `tolerance` along the body (smoothWithin). Where the photo's edge
// is a bridge, a segment longer than `maxBridgeMm` (the silhouette leaves out the points where a
// grid line lies on the edge and joins their neighbours: along a line that runs with the edge
// the chord cuts a convex edge short), that edge is not measured: its difference is
// interpolated between the measured stations either side (held at the ends).
struct EdgeDifferences {
  std::vector<std::size_t> stations;  // indices into the stations given
  std::vector<double> upper, lower;   // as measured (bridged: interpolated)
  std::vector<double> smoothUpper, smoothLower;
  int bridgedUpper = 0, bridgedLower = 0;  // stations whose edge is a bridge
};
EdgeDifferences measureEdgeDifferences(const std::vector<Eigen::Vector2d>& model, const std::vector<Eigen::Vector2d>& photo,
                                       const std::vector<double>& stations, double first, double last, double step,
                                       double tolerance, double maxBridgeMm);

// Whether the closed outline's crossing of station x at height z lies on a segment longer than
// maxLength (a bridge).
bool onBridge(const std::vector<Eigen::Vector2d>& outline, double x, double z, double maxLength);

// Values at the flagged entries replaced by the line between the nearest unflagged ones either
// side (held past the first or last unflagged one; unchanged when none is unflagged).
void interpolateFlagged(std::vector<double>& values, const std::vector<bool>& flagged);

// The slope of the line fitted to values[i] at xs[i] for the measured i from `from` mm on, up to
// i1 (0 with fewer than three): a bend continues along it past the measured span.
double tailSlope(const std::vector<double>& xs, const std::vector<double>& values, const std::vector<bool>& measured, std::size_t i0,
                 std::size_t i1, double from);

// The placement's uncertainty: a line fitted to the digitized points at `anchorXs` (on the head),
// each off by the digitizer's accuracy per axis (curveTolerance/√3), counted at gaugeSigmas
// standard errors. The tolerance at station x grows with the distance from its centre.
struct Placement {
  double centreMm = 0.0;  // the fit's centre along x
  double offsetMm = 0.0;  // its offset's uncertainty there
  double tilt = 0.0;      // its tilt's, radians
  double toleranceAt(double x, double base) const;
};
Placement placementUncertainty(const std::vector<double>& anchorXs, const CorrectionOptions& options);
// The same for the digitized points of `rails` on the head (anchorStart..anchorEndFraction of
// the body length L), where the registration holds the photo's placement.
Placement headPlacement(std::initializer_list<const FairedCurve*> rails, double L, const CorrectionOptions& options);

double smoothstep(double t);

// Moves every point of the rails and sections, their faired curves (their poles), the sections'
// rail contacts and the tips by `map`; names, roles and source lines stay.
void moveCurves(CurveSet& curves, const std::function<Point3(const Point3&)>& map);

}  // namespace bodymodel::detail
