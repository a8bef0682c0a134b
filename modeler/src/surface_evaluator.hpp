#pragma once
// Fast evaluation of a B-spline surface on tensor-product parameter grids (internal to the
// tessellators). Geom_BSplineSurface::D0 costs about a microsecond per point because it
// locates spans and builds basis functions every call; a tessellator evaluates whole iso-v
// lines, so we contract the v-direction once per line ("column curve") and then evaluate
// each point along u with only the p+1 u-basis functions.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

class Geom_BSplineSurface;

namespace bodymodel::detail {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;  // homogeneous (w·x, w·y, w·z, w)

// The surface contracted at one v: homogeneous control points along u and their v-derivative.
struct IsoVCurve {
  double v = 0.0;
  std::vector<Vec4> points;   // one per u-pole
  std::vector<Vec4> dpoints;  // d/dv of points
};

struct SurfacePoint {
  Vec3 p;   // S(u, v), mm
  Vec3 su;  // dS/du
  Vec3 sv;  // dS/dv
  // Unit normal oriented as S_v × S_u (outward on the body convention); zero at a pole.
  Vec3 normal() const;
};

class SurfaceEvaluator {
 public:
  explicit SurfaceEvaluator(const Geom_BSplineSurface& surface);

  double u0() const { return u0_; }
  double u1() const { return u1_; }
  double v0() const { return v0_; }
  double v1() const { return v1_; }
  double uPeriod() const { return u1_ - u0_; }
  // Distinct knot values in u and v (span boundaries), within the bounds.
  const std::vector<double>& uBreaks() const { return uBreaks_; }
  const std::vector<double>& vBreaks() const { return vBreaks_; }

  IsoVCurve isoV(double v) const;
  // u is wrapped into [u0, u1) (the body is closed around).
  SurfacePoint eval(const IsoVCurve& line, double u) const;
  Vec3 point(const IsoVCurve& line, double u) const;
  SurfacePoint eval(double u, double v) const { return eval(isoV(v), u); }
  Vec3 point(double u, double v) const { return point(isoV(v), u); }

 private:
  double wrapU(double u) const;
  // The u-basis functions and derivatives at u (wrapped); returns the first pole's index.
  int uBasis(double u, double* N, double* dN) const;

  int uDegree_ = 0, vDegree_ = 0;
  int nu_ = 0, nv_ = 0;                 // pole counts
  std::vector<double> uKnots_, vKnots_;  // flat (clamped) knot sequences
  std::vector<Vec4> poles_;              // homogeneous, index iu * nv_ + iv
  double u0_ = 0, u1_ = 1, v0_ = 0, v1_ = 1;
  std::vector<double> uBreaks_, vBreaks_;
};

}  // namespace bodymodel::detail
