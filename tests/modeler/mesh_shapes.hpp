#pragma once
// Small meshes with known answers for the mesh writer, reader, validation and inspect
// tests (header only; included by several suites as "modeler/mesh_shapes.hpp").
#include <cmath>
#include <cstdint>
#include <numbers>

#include "bodymodel/mesh.hpp"

namespace bodymodel::test {

// Axis-aligned cube of the given side with its lowest corner at `origin`; six quads,
// counter-clockwise seen from outside. Volume side³, area 6·side².
inline Mesh cubeMesh(double side = 10.0, Eigen::Vector3d origin = Eigen::Vector3d::Zero()) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(origin + side * Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// Regular octahedron with vertices at ±r on each axis; eight triangles, outward.
// Volume 4/3·r³, area 4·√3·r².
inline Mesh octahedronMesh(double r = 10.0) {
  Mesh m;
  m.vertices = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  constexpr auto N = Mesh::kNone;
  m.faces = {{0, 2, 4, N}, {2, 1, 4, N}, {1, 3, 4, N}, {3, 0, 4, N},
             {2, 0, 5, N}, {1, 2, 5, N}, {3, 1, 5, N}, {0, 3, 5, N}};
  return m;
}

// UV sphere of radius r numbered like a grid mesh: vertex 0 the north pole (+z), then
// `rings` rings of `segments` vertices, then the south pole; triangle fans at the poles
// and planar quads between rings, all outward. (rings+1)·segments faces.
inline Mesh uvSphereMesh(double r, int rings, int segments) {
  Mesh m;
  m.vertices.emplace_back(0, 0, r);
  for (int i = 1; i <= rings; ++i) {
    const double theta = std::numbers::pi * i / (rings + 1);
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      m.vertices.emplace_back(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                              r * std::cos(theta));
    }
  }
  m.vertices.emplace_back(0, 0, -r);
  const auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments)); };
  const auto south = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) m.faces.push_back({0, ring(1, j), ring(1, j + 1), Mesh::kNone});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
      m.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)});
  for (int j = 0; j < segments; ++j) m.faces.push_back({ring(rings, j), south, ring(rings, j + 1), Mesh::kNone});
  return m;
}

// Exact volume and area of that polyhedron are not needed: as rings and segments grow they
// approach 4/3·π·r³ and 4·π·r².
inline double sphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
inline double sphereArea(double r) { return 4.0 * std::numbers::pi * r * r; }

// The mesh with every face's orientation reversed (inward normals).
inline Mesh flipped(Mesh m) {
  for (auto& f : m.faces) {
    if (Mesh::isTriangle(f))
      std::swap(f[1], f[2]);
    else
      std::swap(f[1], f[3]);
  }
  return m;
}

// Two meshes side by side as one.
inline Mesh combined(Mesh a, const Mesh& b) {
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) {
    for (auto& i : f)
      if (i != Mesh::kNone) i += offset;
    a.faces.push_back(f);
  }
  return a;
}

}  // namespace bodymodel::test
