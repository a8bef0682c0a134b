#pragma once
// The bend of the tracking model in normalized form (internal to pose.cpp).
//
// The bending part (from the rigid body's end to the tail tip) has length 1. A bend of
// amplitude α (the tail tip's sideways move over that length) turns its axis into the cubic
//   (w·u, α·u³),  u ∈ [0, 1],
// with w chosen so that the cubic is exactly as long as the straight part was: the midline keeps
// its length, leaves the rigid body with zero slope and curvature (the rigid body does not
// move) and ends at exactly α sideways. The station σ (rest arc length) goes to the point at
// arc length σ along the cubic. One table over (α, σ) holds the point and its tangent, so that
// a field costs table look-ups instead of root finding.
namespace bodymodel::tracking {

struct BendPoint {
  double x, y;      // the bent axis point: along the rest axis and sideways, in bending lengths
  double cos, sin;  // the axis tangent's direction there
};

// The bend of one amplitude, interpolated between the table's two nearest amplitudes.
class BendRow {
 public:
  BendRow(const BendPoint* lower, const BendPoint* upper, double weight) : lower_(lower), upper_(upper), weight_(weight) {}
  // σ ≥ 0; beyond the tail tip (σ > 1) the axis goes on straight along the tip's tangent.
  BendPoint at(double sigma) const;

 private:
  const BendPoint* lower_;
  const BendPoint* upper_;
  double weight_;
};

// 0 ≤ alpha ≤ kMaxBendFraction.
BendRow bendRow(double alpha);

}  // namespace bodymodel::tracking
