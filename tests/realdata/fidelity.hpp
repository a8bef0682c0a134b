#pragma once
// How far a built mesh lies from a truth mesh: distances both ways (every vertex of one to the
// other's triangles), by CGAL's AABB tree.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bodymodel/mesh.hpp"

namespace bodymodel::test_support {

struct Fidelity {
  double rmsMm = 0.0;        // the larger of the two directions' RMS
  double hausdorffMm = 0.0;  // the larger of the two directions' maximum
  Eigen::Vector3d worstAt = Eigen::Vector3d::Zero();  // where the maximum is (the vertex it was measured from)
};

class MeshDistance {
 public:
  explicit MeshDistance(const Mesh& mesh) {
    auto p = [&](std::uint32_t i) { return Point(mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z()); };
    for (const auto& f : mesh.faces) {
      triangles_.emplace_back(p(f[0]), p(f[1]), p(f[2]));
      if (!Mesh::isTriangle(f)) triangles_.emplace_back(p(f[0]), p(f[2]), p(f[3]));
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  double operator()(const Eigen::Vector3d& q) const { return std::sqrt(tree_.squared_distance(Point(q.x(), q.y(), q.z()))); }

 private:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Point = Kernel::Point_3;
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  std::vector<Triangle> triangles_;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree_;
};

inline Fidelity fidelity(const Mesh& truth, const Mesh& built) {
  Fidelity out;
  auto oneWay = [&](const Mesh& from, const Mesh& to) {
    const MeshDistance distance(to);
    double sum = 0.0;
    for (const auto& v : from.vertices) {
      const double d = distance(v);
      sum += d * d;
      if (d > out.hausdorffMm) out.hausdorffMm = d, out.worstAt = v;
    }
    out.rmsMm = std::max(out.rmsMm, std::sqrt(sum / static_cast<double>(from.vertices.size())));
  };
  oneWay(built, truth);
  oneWay(truth, built);
  return out;
}

}  // namespace bodymodel::test_support
