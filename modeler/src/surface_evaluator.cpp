#include "surface_evaluator.hpp"

#include <Geom_BSplineSurface.hxx>

#include <algorithm>
#include <cmath>

#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/error.hpp"

namespace bodymodel::detail {

Vec3 SurfacePoint::normal() const {
  const Vec3 n = sv.cross(su);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

SurfaceEvaluator::SurfaceEvaluator(const Geom_BSplineSurface& surface) {
  surface.Bounds(u0_, u1_, v0_, v1_);
  Handle(Geom_BSplineSurface) flat = Handle(Geom_BSplineSurface)::DownCast(surface.Copy());
  if (flat.IsNull()) throw Error(ErrorKind::Internal, "cannot copy the B-spline surface for tessellation");
  // Periodic surfaces are re-expressed with clamped knots over the same range (same geometry).
  if (flat->IsUPeriodic()) flat->SetUNotPeriodic();
  if (flat->IsVPeriodic()) flat->SetVNotPeriodic();
  uDegree_ = flat->UDegree();
  vDegree_ = flat->VDegree();
  nu_ = flat->NbUPoles();
  nv_ = flat->NbVPoles();
  if (uDegree_ > kMaxBSplineDegree || vDegree_ > kMaxBSplineDegree || uDegree_ < 1 || vDegree_ < 1)
    throwGeometryError("surface degree out of the supported range 1..25");
  const TColStd_Array1OfReal& uk = flat->UKnotSequence();
  const TColStd_Array1OfReal& vk = flat->VKnotSequence();
  for (int i = uk.Lower(); i <= uk.Upper(); ++i) uKnots_.push_back(uk(i));
  for (int i = vk.Lower(); i <= vk.Upper(); ++i) vKnots_.push_back(vk(i));
  poles_.resize(static_cast<std::size_t>(nu_) * nv_);
  // Weight() of a non-rational surface is not meaningful (OCC 7.6 returns 0): use 1.
  const bool rational = flat->IsURational() || flat->IsVRational();
  for (int i = 0; i < nu_; ++i)
    for (int j = 0; j < nv_; ++j) {
      const gp_Pnt& P = flat->Pole(i + 1, j + 1);
      const double w = rational ? flat->Weight(i + 1, j + 1) : 1.0;
      poles_[static_cast<std::size_t>(i) * nv_ + j] = Vec4(w * P.X(), w * P.Y(), w * P.Z(), w);
    }
  uBreaks_ = distinctKnots(uKnots_, u0_, u1_);
  vBreaks_ = distinctKnots(vKnots_, v0_, v1_);
}

double SurfaceEvaluator::wrapU(double u) const {
  const double period = u1_ - u0_;
  if (u >= u0_ && u <= u1_) return u;
  double t = std::fmod(u - u0_, period);
  if (t < 0) t += period;
  return u0_ + t;
}

IsoVCurve SurfaceEvaluator::isoV(double v) const {
  v = std::clamp(v, v0_, v1_);
  IsoVCurve line;
  line.v = v;
  double N[kMaxBSplineDegree + 1], dN[kMaxBSplineDegree + 1];
  const int span = findSpan(vKnots_, nv_, vDegree_, v);
  basisFunctions(vKnots_, vDegree_, span, v, N, dN);
  line.points.assign(static_cast<std::size_t>(nu_), Vec4::Zero());
  line.dpoints.assign(static_cast<std::size_t>(nu_), Vec4::Zero());
  const int first = span - vDegree_;
  for (int i = 0; i < nu_; ++i) {
    const Vec4* row = &poles_[static_cast<std::size_t>(i) * nv_ + first];
    Vec4 a = Vec4::Zero(), da = Vec4::Zero();
    for (int l = 0; l <= vDegree_; ++l) {
      a += N[l] * row[l];
      da += dN[l] * row[l];
    }
    line.points[static_cast<std::size_t>(i)] = a;
    line.dpoints[static_cast<std::size_t>(i)] = da;
  }
  return line;
}

int SurfaceEvaluator::uBasis(double u, double* N, double* dN) const {
  u = wrapU(u);
  const int span = findSpan(uKnots_, nu_, uDegree_, u);
  basisFunctions(uKnots_, uDegree_, span, u, N, dN);
  return span - uDegree_;
}

SurfacePoint SurfaceEvaluator::eval(const IsoVCurve& line, double u) const {
  double N[kMaxBSplineDegree + 1], dN[kMaxBSplineDegree + 1];
  const int first = uBasis(u, N, dN);
  Vec4 a = Vec4::Zero(), au = Vec4::Zero(), av = Vec4::Zero();
  for (int k = 0; k <= uDegree_; ++k) {
    const Vec4& c = line.points[static_cast<std::size_t>(first + k)];
    a += N[k] * c;
    au += dN[k] * c;
    av += N[k] * line.dpoints[static_cast<std::size_t>(first + k)];
  }
  SurfacePoint out;
  const double w = a[3];
  out.p = a.head<3>() / w;
  out.su = (au.head<3>() - au[3] * out.p) / w;
  out.sv = (av.head<3>() - av[3] * out.p) / w;
  return out;
}

Vec3 SurfaceEvaluator::point(const IsoVCurve& line, double u) const {
  double N[kMaxBSplineDegree + 1], dN[kMaxBSplineDegree + 1];
  const int first = uBasis(u, N, dN);
  Vec4 a = Vec4::Zero();
  for (int k = 0; k <= uDegree_; ++k) a += N[k] * line.points[static_cast<std::size_t>(first + k)];
  return a.head<3>() / a[3];
}

}  // namespace bodymodel::detail
