#pragma once
// Structured grid meshes of the body surface (the 15×6 tracking model, the 70×22
// electrosensory model, or any L×A), evaluated directly on the NURBS.
#include <vector>

#include "bodymodel/mesh.hpp"

class Geom_BSplineSurface;  // OpenCASCADE

namespace bodymodel {

// How the L stations (rings) are placed along the body.
enum class StationSpacing {
  ArcLength,  // equal arc length along the midline (midpoint of the dorsal and ventral profiles)
  Curvature,  // denser where the dorsal/ventral profiles bend: half uniform, half ∝ √curvature
};

struct GridMeshOptions {
  int stations = 15;  // L: faces along the body (L−1 rings between the two poles); ≥ 2
  int around = 6;     // A: faces around each ring; ≥ 3
  StationSpacing spacing = StationSpacing::ArcLength;
};

// The two standard grids: 15×6, the tracking model, and 70×22, the electrosensory
// (reconstruction) model.
inline GridMeshOptions lowGridOptions() { return {15, 6, StationSpacing::ArcLength}; }
inline GridMeshOptions highGridOptions() { return {70, 22, StationSpacing::ArcLength}; }

// Evaluates a grid mesh on a body surface parametrized as the sweep makes it (v from the
// snout pole to the tail pole, u periodic around from the dorsal seam toward the fish's
// right, so that S_v × S_u points outward). Exactly L·A faces and (L−1)·A + 2 nodes: node 0
// is the snout pole, then rings snout→tail, each starting at the dorsal node (u = u0) and
// going toward the right; the last node is the tail pole. The two pole bands are triangle
// fans, the others quads; faces go ring band by ring band, counter-clockwise seen from
// outside. Nodes around a ring are at equal arc length of that ring.
// Throws an Input error when L < 2 or A < 3.
Mesh makeGridMesh(const Geom_BSplineSurface& surface, const GridMeshOptions& options = {});

// Midline of the surface at v: midpoint of the dorsal point S(u0, v) and the ventral point
// S(u0 + period/2, v). Exposed for tests and the tracking model.
Eigen::Vector3d midlinePoint(const Geom_BSplineSurface& surface, double v);

// v of the L+1 stations makeGridMesh places (first: the snout pole, last: the tail pole).
std::vector<double> gridStationParameters(const Geom_BSplineSurface& surface, const GridMeshOptions& options = {});

// Centroid of the section of the surface at v (the tracking model's midline): the area
// centroid of the iso-v curve seen along x (y, z), at the curve's arc-length mean x. At a pole,
// the pole itself.
Eigen::Vector3d sectionCentroid(const Geom_BSplineSurface& surface, double v);

// Signed volume enclosed by a closed mesh (mm³); positive when faces are oriented outward.
double signedVolume(const Mesh& mesh);

}  // namespace bodymodel
