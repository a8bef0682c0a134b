// writeMesh dispatch and the helpers shared by every mesh writer.
#include "bodymodel/exporters/mesh_writers.hpp"

#include <algorithm>
#include <cctype>

#include "bodymodel/error.hpp"
#include "mesh_writers_common.hpp"

namespace bodymodel {
namespace detail {

void checkMeshIndices(const Mesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Mesh::Face& face = mesh.faces[f];
    const int corners = Mesh::isTriangle(face) ? 3 : 4;
    for (int k = 0; k < corners; ++k) {
      if (face[k] >= n) {
        throwGeometryError("mesh face " + std::to_string(f) + " refers to vertex " +
                           (face[k] == Mesh::kNone ? std::string("kNone") : std::to_string(face[k])) +
                           ", but the mesh has " + std::to_string(n) + " vertices");
      }
    }
  }
}

std::string specimenLabel(const MeshWriteOptions& options) {
  std::string label = options.specimen.empty() ? std::string("bodymodel mesh") : options.specimen;
  for (char& c : label) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) c = ' ';
  }
  return label;
}

std::vector<std::array<std::uint32_t, 3>> splitIntoTriangles(const Mesh& mesh) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(mesh.faces.size() * 2);
  for (const Mesh::Face& f : mesh.faces) {
    triangles.push_back({f[0], f[1], f[2]});
    if (!Mesh::isTriangle(f)) triangles.push_back({f[0], f[2], f[3]});
  }
  return triangles;
}

}  // namespace detail

void writeMesh(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return writeObj(mesh, path, options);
  if (ext == ".ply") return writePly(mesh, path, options);
  if (ext == ".off") return writeOff(mesh, path, options);
  if (ext == ".stl") return writeStl(mesh, path, options);
  if (ext == ".3mf") return write3mf(mesh, path, options);
  if (ext == ".gltf") return writeGltf(mesh, path, options);
  if (ext == ".glb") return writeGlb(mesh, path, options);
  throwInputError(SourceLocation{path.string(), 0, 0},
                  "unknown mesh format '" + ext + "'; expected .obj, .ply, .off, .stl, .3mf, .gltf or .glb");
}

}  // namespace bodymodel
