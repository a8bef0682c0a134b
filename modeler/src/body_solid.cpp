#include "bodymodel/body_solid.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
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

// Faces around in the exchange solid: two still leave OCC 7.6's check running for minutes on
// some sessions; four passed on every session tried (the sample and 35 simulated ones).
constexpr int kExchangeFacesAround = 4;
constexpr double kSewingToleranceMm = 1e-6;  // the faces share their meridians exactly

// The solid of `surface` bounded by kExchangeFacesAround faces, u in [k/n, (k+1)/n] each,
// sewn along their common meridians. Each face has its own segment of the surface (the same
// geometry, by knot insertion): the STEP writer writes a surface per face, and four copies of
// the whole surface would make the file four times larger.
TopoDS_Shape fourFaceSolid(const Handle(Geom_BSplineSurface)& surface) {
  BRepBuilderAPI_Sewing sewing(kSewingToleranceMm);
  const double u0 = surface->UKnot(surface->FirstUKnotIndex()), u1 = surface->UKnot(surface->LastUKnotIndex());
  const double v0 = surface->VKnot(surface->FirstVKnotIndex()), v1 = surface->VKnot(surface->LastVKnotIndex());
  for (int k = 0; k < kExchangeFacesAround; ++k) {
    const double from = u0 + (u1 - u0) * k / kExchangeFacesAround, to = u0 + (u1 - u0) * (k + 1) / kExchangeFacesAround;
    Handle(Geom_BSplineSurface) quarter = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
    quarter->Segment(from, to, v0, v1);
    BRepBuilderAPI_MakeFace face(quarter, 1e-6);
    if (!face.IsDone()) throwGeometryError("cannot make a quarter face of the body surface");
    sewing.Add(face.Face());
  }
  sewing.Perform();
  TopExp_Explorer shells(sewing.SewedShape(), TopAbs_SHELL);
  if (!shells.More()) throwGeometryError("the quarter faces of the body surface do not sew into a shell");
  BRepBuilderAPI_MakeSolid makeSolid(TopoDS::Shell(shells.Current()));
  if (!makeSolid.IsDone()) throwGeometryError("cannot make a solid of the quarter faces of the body surface");
  TopoDS_Solid solid = makeSolid.Solid();
  BRepLib::OrientClosedSolid(solid);
  if (!BRepCheck_Analyzer(solid).IsValid())
    throwGeometryError("the four-face body solid fails OpenCASCADE's validity check (BRepCheck_Analyzer)");
  return solid;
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
  result.exchangeSolid = fourFaceSolid(surface);
  const VolumeAndArea measured = integrate(*surface);
  result.volumeMm3 = measured.volume;
  result.areaMm2 = measured.area;
  if (!(result.volumeMm3 > 0.0))
    throwGeometryError(fmt::format("the body solid has volume {:.3f} mm3; expected a positive volume", result.volumeMm3));
  return result;
}

}  // namespace bodymodel
