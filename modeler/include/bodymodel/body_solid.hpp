#pragma once
// The closed B-rep solid bounded by the body surface, for STEP/IGES export and volume.
#include <Geom_BSplineSurface.hxx>
#include <TopoDS_Shape.hxx>

namespace bodymodel {

struct BodySolid {
  TopoDS_Shape solid;      // one solid, one closed shell, one face (seam on the dorsal rail)
  double volumeMm3 = 0.0;  // > 0
  double areaMm2 = 0.0;
};

// Builds the solid and checks it (BRepCheck_Analyzer valid, closed shell, positive volume);
// a failed check is a geometry error.
BodySolid makeBodySolid(const Handle(Geom_BSplineSurface)& surface);

}  // namespace bodymodel
