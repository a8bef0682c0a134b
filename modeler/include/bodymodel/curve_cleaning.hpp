#pragma once
// Clean-up steps applied to each digitized curve before fairing. Each removal leaves a
// warning that names the point's file:line.
#include <functional>

#include "bodymodel/curve.hpp"

namespace bodymodel {

// Drops points closer than `minDistanceMm` to the previous kept point (a held button,
// a double click). For closed curves also a last point that repeats the first.
void removeDuplicatePoints(DigitizedCurve& curve, double minDistanceMm, bool closed, Warnings& warnings);

struct SlipOptions {
  double slipDistanceMm = 2.0;   // a point this far from the curve faired through the other points is a slip
  double digitizerMm = 0.2;      // the digitizer's accuracy: points whose residual to the fair curve is
                                 // under 4 × this are never tested
  // Points for which this says true are never slips: a section's points on a rail, where a sharp
  // keel (a fin base) stands out of the section as a single point.
  std::function<bool(const Point3&)> keep;
  // Open curves (rails): where the points on either side of a point run in directions this many
  // degrees apart and it lies where they meet (ahead of the ones before, behind the ones after,
  // in their plane), it is a corner of the body, not a slip.
  double cornerTurnDeg = 45.0;
};

// Drops stylus slips: points that lie more than `slipDistanceMm` off the curve faired through
// all the other points (leave-one-out), worst first, refitting after each. Unlike a test
// against the chord of two neighbours it sees a 3 mm slip at 4 mm point spacing, and a real
// feature that several points trace is not one point off the others' curve. Open curves keep
// their ends. A corner (SlipOptions::cornerTurnDeg) is kept: at 4 mm spacing the point at a
// 90° corner lies 2–3 mm off the curve through the others, as far as a slip. Each removal is a
// warning at the point's file:line with its distance. Returns the removed points, each with its
// distance off the curve through the others.
struct RemovedSlip {
  DigitizedPoint point;
  double offMm = 0.0;
};
std::vector<RemovedSlip> removeStylusSlips(DigitizedCurve& curve, const SlipOptions& options, bool closed, Warnings& warnings);

// The same for the two rails: each on its own points, but the corner test of a point next to a
// rail's end looks past that end along the other rail, where the two meet (within `meetMm`): at
// a blunt end (a tail that ends in an edge) the rail's last point before the tip is a corner,
// which the rail alone cannot tell from a slip.
void removeRailSlips(DigitizedCurve& first, DigitizedCurve& second, const SlipOptions& options, double meetMm, Warnings& warnings);

double polylineLength(const std::vector<DigitizedPoint>& points, bool closed);

}  // namespace bodymodel
