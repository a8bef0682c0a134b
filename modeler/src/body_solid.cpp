#include "bodymodel/body_solid.hpp"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <ShapeFix_Shape.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <fmt/format.h>

#include "bodymodel/error.hpp"

namespace bodymodel {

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
  GProp_GProps volume, area;
  // adaptive integration to a relative error of 1e-5: the fixed-order default is off by ~0.2 % on
  // a surface with this many knot spans
  BRepGProp::VolumeProperties(result.solid, volume, 1e-5);
  BRepGProp::SurfaceProperties(result.solid, area, 1e-5);
  result.volumeMm3 = volume.Mass();
  result.areaMm2 = area.Mass();
  if (!(result.volumeMm3 > 0.0))
    throwGeometryError(fmt::format("the body solid has volume {:.3f} mm3; expected a positive volume", result.volumeMm3));
  return result;
}

}  // namespace bodymodel
