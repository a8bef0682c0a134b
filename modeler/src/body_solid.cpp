#include "bodymodel/body_solid.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <ShapeFix_Shape.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <fmt/format.h>

#include "bodymodel/error.hpp"
#include "surface_evaluator.hpp"

namespace bodymodel {
namespace {

struct VolumeAndArea {
  double volume = 0.0, area = 0.0;
};

// Volume (divergence theorem: V = 1/3 ∫∫ S · (S_v × S_u) du dv, S_v × S_u pointing outward)
// and area (∫∫ |S_u × S_v| du dv) of the closed body surface by Gauss–Legendre quadrature on
// every knot span. On a span a bicubic S makes the volume integrand a polynomial of degree 8
// in u and in v, which 5 points integrate exactly; the area integrand is smooth there.
// OpenCASCADE's adaptive BRepGProp reaches the same figures (within 1e-6 relative on the
// sample) in about 20 times the time.
VolumeAndArea integrate(const Geom_BSplineSurface& surface) {
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                       0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                         0.2369268850561891};
  const detail::SurfaceEvaluator s(surface);
  const auto& ub = s.uBreaks();
  const auto& vb = s.vBreaks();
  VolumeAndArea r;
  for (std::size_t j = 0; j + 1 < vb.size(); ++j) {
    const double vHalf = 0.5 * (vb[j + 1] - vb[j]), vMid = 0.5 * (vb[j + 1] + vb[j]);
    for (int b = 0; b < 5; ++b) {
      const detail::IsoVCurve line = s.isoV(vMid + vHalf * kNodes[b]);
      for (std::size_t i = 0; i + 1 < ub.size(); ++i) {
        const double uHalf = 0.5 * (ub[i + 1] - ub[i]), uMid = 0.5 * (ub[i + 1] + ub[i]);
        for (int a = 0; a < 5; ++a) {
          const detail::SurfacePoint p = s.eval(line, uMid + uHalf * kNodes[a]);
          const Eigen::Vector3d n = p.sv.cross(p.su);
          const double w = kWeights[a] * kWeights[b] * uHalf * vHalf;
          r.volume += w * p.p.dot(n) / 3.0;
          r.area += w * n.norm();
        }
      }
    }
  }
  return r;
}

}  // namespace

BodySolid makeBodySolid(const Handle(Geom_BSplineSurface)& surface) {
  // The poles are collapsed rows of control points: MakeFace turns them into degenerated
  // edges, and the periodic u gives one seam edge, as for a sphere.
  BRepBuilderAPI_MakeFace makeFace(surface, 1e-6);
  if (!makeFace.IsDone()) throwGeometryError("cannot make a face of the body surface");
  TopoDS_Shell shell;
  BRep_Builder builder;
  builder.MakeShell(shell);
  builder.Add(shell, makeFace.Face());
  shell.Closed(true);
  BRepBuilderAPI_MakeSolid makeSolid(shell);
  if (!makeSolid.IsDone()) throwGeometryError("cannot make a solid of the body surface");
  TopoDS_Solid solid = makeSolid.Solid();
  BRepLib::OrientClosedSolid(solid);  // outward normals, positive volume

  BodySolid result;
  result.solid = solid;
  BRepCheck_Analyzer check(result.solid);
  if (!check.IsValid()) {
    ShapeFix_Shape fix(result.solid);
    fix.Perform();
    result.solid = fix.Shape();
    if (!BRepCheck_Analyzer(result.solid).IsValid())
      throwGeometryError("the body solid fails OpenCASCADE's validity check (BRepCheck_Analyzer)");
  }
  const VolumeAndArea measured = integrate(*surface);
  result.volumeMm3 = measured.volume;
  result.areaMm2 = measured.area;
  if (!(result.volumeMm3 > 0.0))
    throwGeometryError(fmt::format("the body solid has volume {:.3f} mm3; expected a positive volume", result.volumeMm3));
  return result;
}

}  // namespace bodymodel
