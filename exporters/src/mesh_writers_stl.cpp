// STL writers (binary and ASCII), written by hand: STL is simple, and this keeps the
// 80-byte header, the quad split and the facet normals under our control.
#include <Eigen/Geometry>  // cross products
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/text_file.hpp"
#include "mesh_writers_common.hpp"

namespace bodymodel {
namespace {

static_assert(std::endian::native == std::endian::little, "the binary STL writer assumes a little-endian host");

Eigen::Vector3d facetNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();  // zero for a degenerate facet
}

void putFloat(std::string& bytes, double value) {
  const auto f = static_cast<float>(value);
  char raw[4];
  std::memcpy(raw, &f, 4);
  bytes.append(raw, 4);
}

void putVector(std::string& bytes, const Eigen::Vector3d& v) {
  putFloat(bytes, v.x());
  putFloat(bytes, v.y());
  putFloat(bytes, v.z());
}

void writeBinaryStl(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  const auto triangles = detail::splitIntoTriangles(mesh);
  if (triangles.size() > UINT32_MAX) throwGeometryError("too many triangles for binary STL");
  std::string bytes;
  bytes.reserve(84 + triangles.size() * 50);
  // The header must not start with "solid", or readers take the file for ASCII STL.
  std::string header = "binary STL, units mm, specimen: " + detail::specimenLabel(options);
  header.resize(80, ' ');
  bytes += header;
  const auto count = static_cast<std::uint32_t>(triangles.size());
  char raw[4];
  std::memcpy(raw, &count, 4);
  bytes.append(raw, 4);
  for (const auto& t : triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    putVector(bytes, facetNormal(a, b, c));
    putVector(bytes, a);
    putVector(bytes, b);
    putVector(bytes, c);
    bytes.append(2, '\0');  // attribute byte count
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void writeAsciiStl(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  const std::string name = detail::specimenLabel(options);
  std::string text = "solid " + name + "\n";
  for (const auto& t : detail::splitIntoTriangles(mesh)) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = facetNormal(a, b, c);
    text += fmt::format("  facet normal {:.7g} {:.7g} {:.7g}\n    outer loop\n", n.x(), n.y(), n.z());
    for (const Eigen::Vector3d* p : {&a, &b, &c})
      text += fmt::format("      vertex {:.10g} {:.10g} {:.10g}\n", p->x(), p->y(), p->z());
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid " + name + "\n";
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

void writeStl(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  detail::checkMeshIndices(mesh);
  if (options.stlBinary)
    writeBinaryStl(mesh, out, options);
  else
    writeAsciiStl(mesh, out, options);
  if (!out) throw Error(ErrorKind::Io, "writing the STL stream failed");
}

void writeStl(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { writeStl(mesh, out, options); });
}

}  // namespace bodymodel
