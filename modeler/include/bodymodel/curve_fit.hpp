#pragma once
// Fairing: least-squares B-spline curves through noisy digitized points.
//
// A penalized least-squares fit (P-spline): a generous number of uniformly spaced
// control points, a second-difference roughness penalty whose weight is chosen by
// generalized cross-validation, and parameter correction (each point's parameter moved
// to its closest point on the curve) so that residuals are true point-to-curve
// distances. Interpolating the raw points would copy the digitizer's noise into the body.
#include <Geom_BSplineCurve.hxx>
#include <vector>

#include "bodymodel/curve.hpp"

namespace bodymodel {

struct CurveFitOptions {
  int degree = 3;                     // cubic
  double controlPointsPerPoint = 0.5; // control points = this × points (clamped below)
  int minControlPoints = 6;           // fewer make the curve too stiff for a fish section
  int maxControlPoints = 120;         // more only fit noise
  int parameterCorrectionPasses = 4;  // closest-point reparametrization rounds
};

struct CurveFit {
  Handle(Geom_BSplineCurve) curve;  // open: clamped on [0,1]; closed: periodic on [0,1)
  std::vector<double> parameters;   // closest-point parameter of each input point
  std::vector<double> distances;    // distance of each input point to the curve, mm
  double rms = 0.0;                 // RMS of `distances`, mm
  double max = 0.0;                 // largest of `distances`, mm
  std::size_t worst = 0;            // index of the point with the largest distance
  double smoothing = 0.0;           // penalty weight that cross-validation chose
};

// Fits an open curve (a rail) to ordered points. Needs at least 4 points. `weights`, when
// given, holds one positive weight per point (default: all 1).
CurveFit fitOpenCurve(const std::vector<Point3>& points, const CurveFitOptions& options = {},
                      const std::vector<double>& weights = {});

// Fits a closed, periodic curve (a section) to points ordered around the loop; the
// first point is not repeated at the end. Needs at least 4 points.
CurveFit fitClosedCurve(const std::vector<Point3>& points, const CurveFitOptions& options = {},
                        const std::vector<double>& weights = {});

// Closest parameter on `curve` to `point`, refined by Newton steps from `guess`.
double closestParameter(const Geom_BSplineCurve& curve, const Point3& point, double guess);

}  // namespace bodymodel
