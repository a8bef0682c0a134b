#pragma once
// The watertight triangle mesh for stereolithography: adaptive tessellation of the body
// NURBS until the chord distance is under one printer layer.
#include <cstddef>
#include <optional>

#include "bodymodel/mesh.hpp"

class Geom_BSplineSurface;  // OpenCASCADE

namespace bodymodel {

struct PrintMeshOptions {
  static constexpr std::size_t kMinTargetTriangles = 100;  // fewer cannot close a body with its pole fans
  double maxChordMm = 0.0042;  // largest distance from the mesh to the NURBS, mm (one SLA-50 layer)
  // When set, the chord tolerance is searched instead so that the mesh has this many
  // triangles within 1 %; maxChordMm is then only the starting guess.
  std::optional<std::size_t> targetTriangles;
  int threads = 0;  // worker threads: any N >= 1, or 0 for std::thread::hardware_concurrency();
                    // the output does not depend on it
};

struct PrintMesh {
  Mesh mesh;                    // triangles only, outward, watertight
  double max_chord_mm = 0.0;    // measured chord distance (dense samples in every triangle)
  double tolerance_mm = 0.0;    // the tolerance the mesh was refined for
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t rings = 0;             // rings between the two poles
  std::size_t min_ring_nodes = 0;    // ring node counts vary along the body
  std::size_t max_ring_nodes = 0;
  int refinement_passes = 0;         // verification passes that had to refine
};

// Tessellates a body surface (parametrized as the sweep makes it: v snout pole → tail pole,
// u periodic around from the dorsal seam toward the right, S_v × S_u outward) into rings of
// nodes at adaptively chosen v, each ring with its own adaptively chosen u-nodes, stitched
// ring to ring (pole fans at both ends). Throws an Input error for a non-positive tolerance
// or target, or a negative thread count.
PrintMesh makePrintMesh(const Geom_BSplineSurface& surface, const PrintMeshOptions& options = {});

// Triangles of the parameter-uniform grid (same u-nodes on every ring, equally spaced v)
// that meets the same chord tolerance: the baseline the adaptive mesh is compared with.
std::size_t uniformGridTriangles(const Geom_BSplineSurface& surface, double maxChordMm);

}  // namespace bodymodel
