#pragma once
// Between the body model's types and OpenCASCADE's geometry (internal to the modeler).
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <gp_Pnt.hxx>

#include <Eigen/Core>
#include <array>

#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/curve.hpp"

namespace bodymodel::detail {

inline Point3 toPoint(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

// The curve of `basis` with one pole per row of `poles` (x, y, z).
Handle(Geom_BSplineCurve) makeOccCurve(const BSplineBasis& basis, const Eigen::MatrixX3d& poles);

// The tensor surface of the bases `u` and `v`; coordinate c of the pole (i along u, j along v)
// is poles[c](j, i).
Handle(Geom_BSplineSurface) makeOccSurface(const BSplineBasis& u, const BSplineBasis& v, const std::array<Eigen::MatrixXd, 3>& poles);

}  // namespace bodymodel::detail
