#pragma once
// A plain polygon mesh of triangles and quads, the value every tessellator returns and
// every mesh exporter takes.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace bodymodel {

struct Mesh {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  // A face lists 3 or 4 vertex indices, counter-clockwise seen from outside;
  // a triangle has kNone in its last slot.
  using Face = std::array<std::uint32_t, 4>;

  std::vector<Eigen::Vector3d> vertices;  // mm, body frame
  std::vector<Face> faces;

  static bool isTriangle(const Face& f) { return f[3] == kNone; }
  std::size_t triangleCount() const;  // after splitting quads into two triangles
};

}  // namespace bodymodel
