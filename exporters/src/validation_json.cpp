#include "bodymodel/exporters/validation_json.hpp"

namespace bodymodel {

std::string orientationName(const MeshValidation& v) {
  if (!v.consistentlyOriented) return "inconsistent";
  if (!v.closed) return "consistent (open surface)";
  return v.orientedOutward ? "outward" : "inward";
}

nlohmann::ordered_json validationJson(const MeshValidation& v) {
  nlohmann::ordered_json j;
  j["vertices"] = v.vertices;
  j["faces"] = v.faces;
  j["triangle_faces"] = v.triangleFaces;
  j["quad_faces"] = v.quadFaces;
  j["triangles"] = v.triangles;
  j["parts"] = v.parts;
  j["edges"] = v.edges;
  j["boundary_edges"] = v.boundaryEdges;
  j["non_manifold_edges"] = v.nonManifoldEdges;
  j["non_manifold_vertices"] = v.nonManifoldVertices;
  j["closed"] = v.closed;
  j["manifold"] = v.manifold;
  j["orientation"] = orientationName(v);
  j["consistently_oriented"] = v.consistentlyOriented;
  j["oriented_outward"] = v.orientedOutward;
  j["degenerate_faces"] = v.degenerateFaces;
  j["self_intersecting"] = v.selfIntersectionsChecked ? nlohmann::ordered_json(v.selfIntersecting) : nullptr;
  j["volume_mm3"] = v.volume ? nlohmann::ordered_json(*v.volume) : nullptr;
  j["area_mm2"] = v.area;
  j["bbox_min_mm"] = {v.boxMin.x(), v.boxMin.y(), v.boxMin.z()};
  j["bbox_max_mm"] = {v.boxMax.x(), v.boxMax.y(), v.boxMax.z()};
  j["shortest_edge_mm"] = v.shortestEdge;
  j["longest_edge_mm"] = v.longestEdge;
  return j;
}

}  // namespace bodymodel
