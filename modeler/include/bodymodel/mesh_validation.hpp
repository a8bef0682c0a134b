#pragma once
// Mesh validation: counts, topology (parts, boundary, manifoldness, orientation),
// degenerate faces, self-intersections, volume and area. CGAL does the work on a
// triangulated copy (quads split along their a–c diagonal); it stays private to the modeler.
#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "bodymodel/mesh.hpp"

namespace bodymodel {

struct MeshValidationOptions {
  // CGAL::Polygon_mesh_processing::does_self_intersect; about a second per 100k triangles.
  bool checkSelfIntersections = true;
  // mm: a face with an edge shorter than this, or a triangle (of a quad's split) whose
  // height over its longest edge is below it, is degenerate.
  double degenerateToleranceMm = 1e-9;
  // Threads of the self-intersection test: 1, or more to test two halves of a large mesh side
  // by side (0: one per hardware thread). The findings do not depend on it.
  int threads = 0;
};

struct MeshValidation {
  // Counts as stored.
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t triangleFaces = 0;
  std::size_t quadFaces = 0;
  std::size_t triangles = 0;             // after splitting quads
  std::size_t unreferencedVertices = 0;  // used by no face

  // Topology (edges counted on the faces as stored, so quad diagonals never appear).
  std::size_t parts = 0;                // connected through shared edges
  std::size_t edges = 0;                // distinct undirected edges
  std::size_t boundaryEdges = 0;        // used by one face
  std::size_t nonManifoldEdges = 0;     // used by three or more faces
  std::size_t nonManifoldVertices = 0;  // whose faces form more than one fan
  bool manifold = false;                // no non-manifold edge or vertex
  bool closed = false;                  // manifold and no boundary edge
  bool consistentlyOriented = false;    // every interior edge run in opposite directions by its two faces
  bool orientedOutward = false;         // closed, consistent, and every part's signed volume > 0

  // Geometry.
  std::size_t degenerateFaces = 0;
  bool selfIntersectionsChecked = false;
  bool selfIntersecting = false;        // meaningful only when selfIntersectionsChecked
  std::optional<Eigen::Vector3d> selfIntersectionAt;  // mm: a point of the first intersecting pair, when selfIntersecting
  std::optional<double> volume;         // mm³, enclosed volume (≥ 0); only when closed
  double signedVolume = 0.0;            // mm³, with the faces as oriented (origin-dependent if open)
  double area = 0.0;                    // mm²
  double shortestEdge = 0.0;            // mm (0 when there are no edges)
  double longestEdge = 0.0;             // mm
  Eigen::Vector3d boxMin = Eigen::Vector3d::Zero();  // mm, bounding box of the referenced vertices
  Eigen::Vector3d boxMax = Eigen::Vector3d::Zero();
};

// Throws a Geometry error when a face refers to a vertex the mesh does not have.
MeshValidation validateMesh(const Mesh& mesh, const MeshValidationOptions& options = {});

// The validation of `moved`: a mesh with the faces `original` was computed for, up to the
// numbering of its vertices, and as many vertices, each moved (rounded to float32 by a file
// format, say). Counts and topology are those of `original`; degenerate faces, volume, area,
// edge lengths and the box are computed from `moved`'s positions. When `original` is not one
// closed, consistently oriented shell (its orientation then needs CGAL) this is validateMesh.
// Never tests self-intersections. About a tenth of validateMesh on a print mesh.
MeshValidation validateMovedMesh(const Mesh& moved, const MeshValidation& original, const MeshValidationOptions& options = {});

}  // namespace bodymodel
