#include "occ_geometry.hpp"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>

namespace bodymodel::detail {
namespace {

// OpenCASCADE's knots and multiplicities of a basis: the breaks, the ends of a clamped one
// repeated degree+1 times (a periodic one lists each break once, 0 and 1 included).
struct OccKnots {
  TColStd_Array1OfReal knots;
  TColStd_Array1OfInteger mults;

  explicit OccKnots(const BSplineBasis& b)
      : knots(1, static_cast<int>(b.breaks.size())), mults(1, static_cast<int>(b.breaks.size())) {
    const int count = static_cast<int>(b.breaks.size());
    for (int k = 0; k < count; ++k) {
      knots(k + 1) = b.breaks[static_cast<std::size_t>(k)];
      mults(k + 1) = (!b.periodic && (k == 0 || k == count - 1)) ? b.degree + 1 : 1;
    }
  }
};

}  // namespace

Handle(Geom_BSplineCurve) makeOccCurve(const BSplineBasis& basis, const Eigen::MatrixX3d& poles) {
  TColgp_Array1OfPnt points(1, basis.poles);
  for (int i = 0; i < basis.poles; ++i) points(i + 1) = gp_Pnt(poles(i, 0), poles(i, 1), poles(i, 2));
  const OccKnots k(basis);
  // OCC numbers periodic poles like our unclamped basis folded mod n (checked in tests).
  return new Geom_BSplineCurve(points, k.knots, k.mults, basis.degree, basis.periodic);
}

Handle(Geom_BSplineSurface) makeOccSurface(const BSplineBasis& u, const BSplineBasis& v, const std::array<Eigen::MatrixXd, 3>& poles) {
  TColgp_Array2OfPnt grid(1, u.poles, 1, v.poles);
  for (int i = 0; i < u.poles; ++i)
    for (int j = 0; j < v.poles; ++j) grid(i + 1, j + 1) = gp_Pnt(poles[0](j, i), poles[1](j, i), poles[2](j, i));
  const OccKnots ku(u), kv(v);
  return new Geom_BSplineSurface(grid, ku.knots, kv.knots, ku.mults, kv.mults, u.degree, v.degree, u.periodic, v.periodic);
}

}  // namespace bodymodel::detail
