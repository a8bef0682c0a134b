#pragma once
// Clean-up steps applied to each digitized curve before fairing. Each removal leaves a
// warning that names the point's file:line.
#include "bodymodel/curve.hpp"

namespace bodymodel {

// Drops points closer than `minDistanceMm` to the previous kept point (a held button,
// a double click). For closed curves also a last point that repeats the first.
void removeDuplicatePoints(DigitizedCurve& curve, double minDistanceMm, bool closed, Warnings& warnings);

// Drops isolated spikes: a point more than `slipDistanceMm` off the chord of its two
// neighbours and more than 1.5 times as far off it as that chord is long (it goes out and
// comes back). Open curves keep their ends.
void removeStylusSlips(DigitizedCurve& curve, double slipDistanceMm, bool closed, Warnings& warnings);

double polylineLength(const std::vector<DigitizedPoint>& points, bool closed);

}  // namespace bodymodel
