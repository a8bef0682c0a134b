#pragma once
// The closed B-rep solid bounded by the body surface, for STEP/IGES export and volume.
#include <Geom_BSplineSurface.hxx>
#include <TopoDS_Shape.hxx>

namespace bodymodel {

struct BodySolid {
  TopoDS_Shape solid;      // one solid, one closed shell, one face (seam on the dorsal rail)
  // The same solid bounded by four faces, each a quarter of the surface around, meeting along
  // meridians: what STEP is written from. OCC's STEP writer keeps only a vertex loop of a face
  // that closes on itself, its reader rebuilds it as a periodic face with a seam, and on that
  // face OCC 7.6's BRepAlgoAPI_Check (FreeCAD's shape.check) is fragile at the pointed tail
  // tip: a false SelfIntersect on the sample, minutes of work on other sessions. Faces of a
  // quarter turn each are bounded by real edges, and the check passes.
  TopoDS_Shape exchangeSolid;
  double volumeMm3 = 0.0;  // > 0
  double areaMm2 = 0.0;
};

// Builds the solid and its four-face copy and checks them (BRepCheck_Analyzer valid, closed
// shell, positive volume); a failed check is a geometry error.
BodySolid makeBodySolid(const Handle(Geom_BSplineSurface)& surface);

}  // namespace bodymodel
