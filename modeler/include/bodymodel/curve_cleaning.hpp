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
};

// Drops stylus slips: points that lie more than `slipDistanceMm` off the curve faired through
// all the other points (leave-one-out), worst first, refitting after each. Unlike a test
// against the chord of two neighbours it sees a 3 mm slip at 4 mm point spacing, and a real
// feature that several points trace is not one point off the others' curve. Open curves keep
// their ends. Each removal is a warning at the point's file:line with its distance.
// Returns the removed points, each with its distance off the curve through the others.
struct RemovedSlip {
  DigitizedPoint point;
  double offMm = 0.0;
};
std::vector<RemovedSlip> removeStylusSlips(DigitizedCurve& curve, const SlipOptions& options, bool closed, Warnings& warnings);

double polylineLength(const std::vector<DigitizedPoint>& points, bool closed);

}  // namespace bodymodel
