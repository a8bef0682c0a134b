// Mesh validation. Edge statistics, fans and degenerate faces are counted on the faces as
// stored; parts, closedness, volume, area and self-intersections come from CGAL's polygon
// soup chain on a triangulated copy: orient_polygon_soup → polygon_soup_to_polygon_mesh →
// (closed) orient_to_bound_a_volume → volume / area / self_intersections.
#include "bodymodel/mesh_validation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <optional>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/parallel.hpp"

namespace bodymodel {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<CgalPoint>;
namespace PMP = CGAL::Polygon_mesh_processing;

int cornerCount(const Mesh::Face& f) { return Mesh::isTriangle(f) ? 3 : 4; }

void checkIndices(const Mesh& mesh) {
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < cornerCount(mesh.faces[f]); ++k)
      if (mesh.faces[f][k] >= mesh.vertices.size())
        throwGeometryError("mesh face " + std::to_string(f) + " refers to vertex " + std::to_string(mesh.faces[f][k]) +
                           ", but the mesh has " + std::to_string(mesh.vertices.size()) + " vertices");
}

// --- Edge statistics on the faces as stored -------------------------------------------

// Every use of an edge by a face: the edge as its lower and higher vertex index, and whether
// the face runs it backward (from the higher to the lower). Sorted, the uses of one edge lie
// together: sorting is several times faster than a hash map of the edges on a print mesh.
struct EdgeUse {
  std::uint64_t key;
  bool backward;
  bool operator<(const EdgeUse& other) const { return key != other.key ? key < other.key : backward < other.backward; }
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

void countEdges(const Mesh& mesh, MeshValidation& out) {
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.faces.size() * 4);
  for (const Mesh::Face& f : mesh.faces) {
    const int n = cornerCount(f);
    for (int k = 0; k < n; ++k) {
      const std::uint32_t a = f[k], b = f[(k + 1) % n];
      if (a == b) continue;  // a collapsed corner: the face is degenerate, not an edge
      uses.push_back({edgeKey(a, b), a > b});
    }
  }
  std::sort(uses.begin(), uses.end());
  bool consistent = true;
  out.shortestEdge = uses.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (std::size_t first = 0, last; first < uses.size(); first = last) {
    std::size_t backward = 0;
    for (last = first; last < uses.size() && uses[last].key == uses[first].key; ++last) backward += uses[last].backward;
    const std::size_t faces = last - first, forward = faces - backward;
    ++out.edges;
    if (faces == 1) ++out.boundaryEdges;
    if (faces >= 3) ++out.nonManifoldEdges;
    if (forward > 1 || backward > 1) consistent = false;
    const std::uint64_t key = uses[first].key;
    const double length =
        (mesh.vertices[static_cast<std::uint32_t>(key >> 32)] - mesh.vertices[static_cast<std::uint32_t>(key)]).norm();
    out.shortestEdge = std::min(out.shortestEdge, length);
    out.longestEdge = std::max(out.longestEdge, length);
  }
  out.consistentlyOriented = consistent && !mesh.faces.empty();
}

// The corners of the faces grouped by vertex: those at vertex v are corners[offsets[v]] up to
// corners[offsets[v + 1]], each with the vertices before and after it around its face.
struct CornersByVertex {
  struct Corner {
    std::uint32_t prev, next;
  };
  std::vector<std::size_t> offsets;
  std::vector<Corner> corners;
};

CornersByVertex cornersByVertex(const Mesh& mesh) {
  CornersByVertex c;
  c.offsets.assign(mesh.vertices.size() + 1, 0);
  for (const Mesh::Face& f : mesh.faces)
    for (int k = 0; k < cornerCount(f); ++k) ++c.offsets[f[k] + 1];
  std::partial_sum(c.offsets.begin(), c.offsets.end(), c.offsets.begin());
  c.corners.resize(c.offsets.back());
  std::vector<std::size_t> filled(c.offsets.begin(), c.offsets.end() - 1);
  for (const Mesh::Face& f : mesh.faces) {
    const int n = cornerCount(f);
    for (int k = 0; k < n; ++k) c.corners[filled[f[k]]++] = {f[(k + n - 1) % n], f[(k + 1) % n]};
  }
  return c;
}

// A vertex is manifold when its faces form one fan: faces joined through the edges at
// the vertex make one group. Also counts unreferenced vertices.
void countVertexFans(const Mesh& mesh, MeshValidation& out) {
  const CornersByVertex all = cornersByVertex(mesh);
  std::vector<std::size_t> parent;
  std::vector<std::pair<std::uint32_t, std::size_t>> touching;  // (neighbour vertex, corner), sorted
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const std::size_t begin = all.offsets[v], count = all.offsets[v + 1] - begin;
    if (count == 0) {
      ++out.unreferencedVertices;
      continue;
    }
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    const auto find = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    // Corners that touch the same neighbour share an edge at v: one group.
    touching.clear();
    for (std::size_t c = 0; c < count; ++c) {
      touching.emplace_back(all.corners[begin + c].prev, c);
      touching.emplace_back(all.corners[begin + c].next, c);
    }
    std::sort(touching.begin(), touching.end());
    for (std::size_t i = 1; i < touching.size(); ++i)
      if (touching[i].first == touching[i - 1].first) parent[find(touching[i].second)] = find(touching[i - 1].second);
    std::size_t fans = 0;
    for (std::size_t c = 0; c < count; ++c) fans += find(c) == c;
    if (fans > 1) ++out.nonManifoldVertices;
  }
}

// --- Geometry on the faces as stored --------------------------------------------------

bool degenerateTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double tol) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  if (longest <= tol) return true;
  const double twiceArea = (b - a).cross(c - a).norm();
  return twiceArea / longest <= tol;  // the height over the longest edge
}

bool degenerateFace(const Mesh& mesh, const Mesh::Face& f, double tol) {
  const int n = cornerCount(f);
  for (int k = 0; k < n; ++k)
    if ((mesh.vertices[f[k]] - mesh.vertices[f[(k + 1) % n]]).norm() <= tol) return true;
  const auto& v = mesh.vertices;
  if (degenerateTriangle(v[f[0]], v[f[1]], v[f[2]], tol)) return true;
  return n == 4 && degenerateTriangle(v[f[0]], v[f[2]], v[f[3]], tol);
}

// --- CGAL on the triangulated copy ----------------------------------------------------

// The triangles of the soup keep the orientation of the faces as stored; triangles with a
// repeated vertex index are left out (CGAL's soup functions reject them).
struct TriangleSoup {
  std::vector<CgalPoint> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

TriangleSoup triangulatedSoup(const Mesh& mesh) {
  TriangleSoup soup;
  soup.points.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& p : mesh.vertices) soup.points.emplace_back(p.x(), p.y(), p.z());
  const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a != b && b != c && c != a) soup.triangles.push_back({a, b, c});
  };
  for (const Mesh::Face& f : mesh.faces) {
    add(f[0], f[1], f[2]);
    if (!Mesh::isTriangle(f)) add(f[0], f[2], f[3]);
  }
  return soup;
}

// True when the mesh's face has the same orientation as the soup triangle (same cyclic order
// of positions), false when it is reversed.
bool sameOrientation(const SurfaceMesh& sm, SurfaceMesh::Face_index f, const std::array<CgalPoint, 3>& triangle) {
  std::array<CgalPoint, 3> corners;
  std::size_t k = 0;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
    if (k < 3) corners[k++] = sm.point(v);
  for (std::size_t shift = 0; shift < 3; ++shift)
    if (corners[shift] == triangle[0] && corners[(shift + 1) % 3] == triangle[1] && corners[(shift + 2) % 3] == triangle[2])
      return true;
  return false;
}

using FaceList = std::vector<SurfaceMesh::Face_index>;

bool anySelfIntersection(const FaceList& faces, const SurfaceMesh& sm) {
  return !faces.empty() && PMP::does_self_intersect<CGAL::Sequential_tag>(faces, sm);
}

// Where a mesh that does intersect itself does: the centroid of the first face of the first
// pair CGAL reports (only on a mesh already found to intersect, so its cost does not matter).
std::optional<Eigen::Vector3d> firstSelfIntersection(const SurfaceMesh& sm) {
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections<CGAL::Sequential_tag>(sm, std::back_inserter(pairs));
  if (pairs.empty()) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int corners = 0;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(pairs.front().first), sm)) {
    const CgalPoint& p = sm.point(v);
    sum += Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    ++corners;
  }
  return sum / std::max(corners, 1);
}

// The non-degenerate triangles intersect each other anywhere but in shared vertices/edges.
// (Degenerate triangles are left out: CGAL would report each as intersecting itself, and
// they are counted separately.)
//
// On two threads the faces are split at the median of their lowest x: faces starting left of
// the cut (A) and the others (B). A pair within A or within B is found by testing each half on
// its own, side by side; a pair across the cut needs a face of A that reaches the cut and a
// face of B that starts before the farthest of those ends, so testing those few together
// finds it. CGAL's own parallel test (TBB) was slower than one thread on this machine.
bool selfIntersects(const SurfaceMesh& sm, int threads) {
  FaceList faces;
  std::vector<std::pair<double, double>> spans;  // x extent of each face
  for (auto f : sm.faces()) {
    if (PMP::is_degenerate_triangle_face(f, sm)) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) lo = std::min(lo, sm.point(v).x()), hi = std::max(hi, sm.point(v).x());
    faces.push_back(f);
    spans.emplace_back(lo, hi);
  }
  if (threads <= 1 || faces.size() < 20000) return anySelfIntersection(faces, sm);
  std::vector<double> lows(spans.size());
  for (std::size_t i = 0; i < spans.size(); ++i) lows[i] = spans[i].first;
  std::nth_element(lows.begin(), lows.begin() + static_cast<std::ptrdiff_t>(lows.size() / 2), lows.end());
  const double cut = lows[lows.size() / 2];
  FaceList left, right;
  double reach = -std::numeric_limits<double>::infinity();  // farthest x a face of A reaches past the cut
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (spans[i].first < cut) {
      left.push_back(faces[i]);
      if (spans[i].second >= cut) reach = std::max(reach, spans[i].second);
    } else {
      right.push_back(faces[i]);
    }
  }
  FaceList across;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if ((spans[i].first < cut && spans[i].second >= cut) || (spans[i].first >= cut && spans[i].first <= reach)) across.push_back(faces[i]);
  bool leftHits = false;
  std::thread other([&] { leftHits = anySelfIntersection(left, sm); });
  const bool rightHits = anySelfIntersection(right, sm);
  other.join();
  return leftHits || rightHits || anySelfIntersection(across, sm);
}

// True when the stored faces already form a valid polygon mesh of the soup's triangles: all
// triangles, none dropped, every edge used at most twice and in opposite directions, one
// fan at every vertex (the figures countEdges and countVertexFans found). CGAL's own test of
// the soup would find the same, at a third of a validation's time on a print mesh.
bool storedFacesAreAPolygonMesh(const MeshValidation& out, const TriangleSoup& soup) {
  return out.quadFaces == 0 && soup.triangles.size() == out.faces && out.manifold && out.consistentlyOriented;
}

// Orients every part so that the mesh bounds a volume (outer shells outward, cavities
// inward); the input was oriented outward when no triangle had to be flipped.
bool orientedOutwardByCgal(const Mesh& mesh, const std::vector<std::array<std::size_t, 3>>& asStored, SurfaceMesh& sm,
                           MeshValidation& out) {
  PMP::orient_to_bound_a_volume(sm);
  out.volume = std::abs(PMP::volume(sm));
  std::size_t i = 0;
  for (auto f : sm.faces()) {  // faces come in soup order
    const auto& t = asStored[i++];
    const auto point = [&](std::size_t k) { return CgalPoint(mesh.vertices[k].x(), mesh.vertices[k].y(), mesh.vertices[k].z()); };
    if (!sameOrientation(sm, f, {point(t[0]), point(t[1]), point(t[2])})) return false;
  }
  return out.consistentlyOriented;
}

void analyseWithCgal(const Mesh& mesh, const MeshValidationOptions& options, MeshValidation& out) {
  TriangleSoup soup = triangulatedSoup(mesh);
  if (soup.triangles.empty()) return;
  const bool polygonMesh = storedFacesAreAPolygonMesh(out, soup);
  const std::vector<std::array<std::size_t, 3>> asStored = soup.triangles;
  // Orient only when needed: orient_polygon_soup also duplicates the points of
  // non-manifold vertices so that the soup becomes a valid polygon mesh.
  if (!polygonMesh && !PMP::is_polygon_soup_a_polygon_mesh(soup.triangles)) PMP::orient_polygon_soup(soup.points, soup.triangles);
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, sm);
  if (sm.number_of_faces() != asStored.size())
    throw Error(ErrorKind::Internal, "CGAL's polygon_soup_to_polygon_mesh changed the number of triangles");

  auto component = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  out.parts = PMP::connected_components(sm, component);
  out.area = PMP::area(sm);
  out.closed = out.manifold && out.boundaryEdges == 0 && CGAL::is_closed(sm);

  if (out.closed && out.parts == 1 && out.consistentlyOriented) {
    // One closed, consistently oriented shell bounds its volume outward exactly when its
    // signed volume is positive; no nesting of parts to sort out.
    out.volume = std::abs(out.signedVolume);
    out.orientedOutward = out.signedVolume > 0;
  } else if (out.closed) {
    out.orientedOutward = orientedOutwardByCgal(mesh, asStored, sm, out);
  }

  if (options.checkSelfIntersections) {
    out.selfIntersectionsChecked = true;
    out.selfIntersecting = selfIntersects(sm, resolveThreads(options.threads));
    if (out.selfIntersecting) out.selfIntersectionAt = firstSelfIntersection(sm);
  }
}

// Degenerate faces, signed volume and bounding box, from the faces as stored.
void measureFaces(const Mesh& mesh, double degenerateToleranceMm, MeshValidation& out) {
  bool anyVertex = false;
  for (const Mesh::Face& f : mesh.faces) {
    if (degenerateFace(mesh, f, degenerateToleranceMm)) ++out.degenerateFaces;
    const auto& v = mesh.vertices;
    out.signedVolume += v[f[0]].dot(v[f[1]].cross(v[f[2]])) / 6.0;
    if (!Mesh::isTriangle(f)) out.signedVolume += v[f[0]].dot(v[f[2]].cross(v[f[3]])) / 6.0;
    for (int k = 0; k < cornerCount(f); ++k) {
      out.boxMin = anyVertex ? out.boxMin.cwiseMin(v[f[k]]) : v[f[k]];
      out.boxMax = anyVertex ? out.boxMax.cwiseMax(v[f[k]]) : v[f[k]];
      anyVertex = true;
    }
  }
}

// The shortest and longest edge, from the faces' sides (every edge is a side of a face).
void measureEdges(const Mesh& mesh, MeshValidation& out) {
  out.shortestEdge = out.edges == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  out.longestEdge = 0.0;
  for (const Mesh::Face& f : mesh.faces) {
    const int n = cornerCount(f);
    for (int k = 0; k < n; ++k) {
      const std::uint32_t a = f[k], b = f[(k + 1) % n];
      if (a == b) continue;
      const double length = (mesh.vertices[std::min(a, b)] - mesh.vertices[std::max(a, b)]).norm();
      out.shortestEdge = std::min(out.shortestEdge, length);
      out.longestEdge = std::max(out.longestEdge, length);
    }
  }
}

// The area of the triangulated faces, as CGAL's area of its polygon mesh sums it.
double triangleArea(const Mesh& mesh) {
  const TriangleSoup soup = triangulatedSoup(mesh);
  double area = 0.0;
  for (const auto& t : soup.triangles)
    area += std::sqrt(Kernel::Compute_squared_area_3()(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]));
  return area;
}

}  // namespace

MeshValidation validateMesh(const Mesh& mesh, const MeshValidationOptions& options) {
  checkIndices(mesh);
  MeshValidation out;
  out.vertices = mesh.vertices.size();
  out.faces = mesh.faces.size();
  for (const Mesh::Face& f : mesh.faces) ++(Mesh::isTriangle(f) ? out.triangleFaces : out.quadFaces);
  out.triangles = out.triangleFaces + 2 * out.quadFaces;

  countEdges(mesh, out);
  countVertexFans(mesh, out);
  out.manifold = out.nonManifoldEdges == 0 && out.nonManifoldVertices == 0 && !mesh.faces.empty();
  measureFaces(mesh, options.degenerateToleranceMm, out);
  analyseWithCgal(mesh, options, out);
  return out;
}

MeshValidation validateMovedMesh(const Mesh& moved, const MeshValidation& original, const MeshValidationOptions& options) {
  const bool oneOutwardTestedShell = original.closed && original.parts == 1 && original.consistentlyOriented;
  if (!oneOutwardTestedShell || moved.vertices.size() != original.vertices || moved.faces.size() != original.faces)
    return validateMesh(moved, options);
  checkIndices(moved);
  MeshValidation out = original;  // counts and topology: the same faces
  out.degenerateFaces = 0;
  out.signedVolume = 0.0;
  measureFaces(moved, options.degenerateToleranceMm, out);
  measureEdges(moved, out);
  out.area = triangleArea(moved);
  // One closed, consistently oriented shell (as in analyseWithCgal).
  out.volume = std::abs(out.signedVolume);
  out.orientedOutward = out.signedVolume > 0;
  out.selfIntersectionsChecked = false;
  out.selfIntersecting = false;
  out.selfIntersectionAt.reset();
  return out;
}

}  // namespace bodymodel
