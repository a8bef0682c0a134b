#pragma once
// Test surfaces with analytic answers for the tessellation tests and benchmark: a prolate
// spheroid (or ellipsoid) of revolution as a rational Geom_BSplineSurface following the
// body conventions (v: snout pole at x = 0 → tail pole at x = 2a; u: from the dorsal seam
// (+z) toward the fish's right (+y)).
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "bodymodel/mesh.hpp"

namespace bodymodel::test {

// Half-axes: a along x, b along y (right), c along z (dorsal); mm.
inline Handle(Geom_BSplineSurface) makeSpheroid(double a = 95.0, double b = 12.0, double c = 12.0) {
  // Ellipse in the xz plane centred at (a, 0, 0): P(θ) = C + a cosθ x − c sinθ z (normal +y);
  // θ ∈ [π, 2π] runs snout → dorsal → tail.
  Handle(Geom_Ellipse) ellipse = new Geom_Ellipse(gp_Ax2(gp_Pnt(a, 0, 0), gp_Dir(0, 1, 0), gp_Dir(1, 0, 0)), a, c);
  Handle(Geom_TrimmedCurve) profile = new Geom_TrimmedCurve(ellipse, M_PI, 2 * M_PI);
  // Rotating about −x takes +z toward +y: u increases toward the right.
  Handle(Geom_SurfaceOfRevolution) revolution = new Geom_SurfaceOfRevolution(profile, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(-1, 0, 0)));
  Handle(Geom_BSplineSurface) s = GeomConvert::SurfaceToBSplineSurface(revolution);
  if (b != c) {  // an affine map of the control points is exact for rational B-splines
    for (int i = 1; i <= s->NbUPoles(); ++i)
      for (int j = 1; j <= s->NbVPoles(); ++j) {
        gp_Pnt p = s->Pole(i, j);
        p.SetY(p.Y() * b / c);
        s->SetPole(i, j, p, s->Weight(i, j));
      }
  }
  return s;
}

// A 190 mm laterally flattened, fish-like non-rational surface interpolated through rings,
// periodic in u, with collapsed pole rows.
inline Handle(Geom_BSplineSurface) makeFittedFish() {
  const int nu = 24, nv = 31;
  TColgp_Array2OfPnt points(1, nu, 1, nv);
  for (int j = 1; j <= nv; ++j) {
    const double s = double(j - 1) / (nv - 1);
    const double t = 0.5 * (1 - std::cos(M_PI * s));  // denser near the ends
    const double x = 190.0 * t;
    const double height = 14.0 * std::pow(t, 0.5) * std::pow(1 - t, 0.9) * 1.9;
    const double width = 0.55 * height;
    for (int i = 1; i <= nu; ++i) {
      const double a = 2 * M_PI * (i - 1) / nu;
      points(i, j) = gp_Pnt(x, width * std::sin(a), height * std::cos(a) * (std::cos(a) < 0 ? 1.2 : 1.0));
    }
  }
  GeomAPI_PointsToBSplineSurface fit;
  fit.Interpolate(points, Approx_IsoParametric, Standard_True);
  return fit.Surface();
}

// Exact distance from (x, ρ) to the ellipse (x/e0)² + (ρ/e1)² = 1, e0 ≥ e1, x, ρ ≥ 0
// (D. Eberly, "Distance from a point to an ellipse", robust bisection).
inline double distanceToEllipse(double e0, double e1, double y0, double y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
      if (g == 0) return 0.0;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double n0 = r0 * z0;
      double s0 = z1 - 1, s1 = g < 0 ? 0 : std::hypot(n0, z1) - 1, s = 0;
      for (int i = 0; i < 200; ++i) {
        s = 0.5 * (s0 + s1);
        if (s == s0 || s == s1) break;
        const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1);
        const double gs = ratio0 * ratio0 + ratio1 * ratio1 - 1;
        if (gs > 0) s0 = s; else if (gs < 0) s1 = s; else break;
      }
      const double x0 = r0 * y0 / (s + r0), x1 = y1 / (s + 1);
      return std::hypot(x0 - y0, x1 - y1);
    }
    return std::abs(y1 - e1);
  }
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    const double x0 = e0 * xde0, x1 = e1 * std::sqrt(std::max(0.0, 1 - xde0 * xde0));
    return std::hypot(x0 - y0, x1);
  }
  return std::abs(y0 - e0);
}

// Exact distance from p to the spheroid of makeSpheroid(a, b, b).
inline double distanceToSpheroid(const Eigen::Vector3d& p, double a, double b) {
  return distanceToEllipse(a, b, std::abs(p.x() - a), std::hypot(p.y(), p.z()));
}

// Every undirected edge with the number of faces using it, and whether each edge is used
// once in each direction (consistent orientation).
struct EdgeCheck {
  std::size_t edges = 0, boundaryOrNonManifold = 0, misoriented = 0;
};
inline EdgeCheck checkEdges(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 0; k < n; ++k) directed[{f[k], f[(k + 1) % n]}]++;
  }
  EdgeCheck out;
  for (const auto& [e, count] : directed) {
    const auto back = directed.find({e.second, e.first});
    const int reverse = back == directed.end() ? 0 : back->second;
    if (e.first < e.second || reverse == 0) ++out.edges;
    if (count != 1 || reverse != 1) ++out.boundaryOrNonManifold;
    if (count > 1) ++out.misoriented;
  }
  return out;
}

// Number of connected parts (faces linked through shared vertices).
inline std::size_t connectedParts(const Mesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      used[f[k]] = true;
      parent[find(f[k])] = find(f[0]);
    }
  }
  std::size_t parts = 0;
  for (std::uint32_t i = 0; i < parent.size(); ++i)
    if (used[i] && find(i) == i) ++parts;
  return parts;
}

// Surface area of a mesh (mm²).
inline double meshArea(const Mesh& mesh) {
  double area = 0;
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 1; k + 1 < n; ++k)
      area += 0.5 * (mesh.vertices[f[k]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[k + 1]] - mesh.vertices[f[0]]).norm();
  }
  return area;
}

// Area of a prolate spheroid with half-axes a > b = c.
inline double spheroidArea(double a, double b) {
  const double e = std::sqrt(1 - b * b / (a * a));
  return 2 * M_PI * b * b * (1 + a / (b * e) * std::asin(e));
}

}  // namespace bodymodel::test
