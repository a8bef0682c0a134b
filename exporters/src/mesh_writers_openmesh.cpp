// OBJ, PLY and OFF writers through OpenMesh: the Mesh is copied into an OpenMesh
// polygon mesh with the same vertex and face order, so quads stay quads.
#include <OpenMesh/Core/IO/MeshIO.hh>  // must precede the mesh type headers
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <fstream>
#include <sstream>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/text_file.hpp"
#include "mesh_writers_common.hpp"

namespace bodymodel {
namespace {

// Double points, so the copy is exact (OpenMesh's writers then emit float32).
struct DoubleTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// Significant digits of ASCII coordinates. OpenMesh's writers pass points through
// float32 (about 1e-5 mm on a 200 mm body, far below the 4.2 µm print layer).
constexpr std::streamsize kAsciiDigits = 10;

OpenMeshPoly toOpenMesh(const Mesh& mesh) {
  static const bool quietLog = [] {  // OpenMesh logs "[OBJWriter] : write file" on every write
    omlog().disable();
    return true;
  }();
  (void)quietLog;
  detail::checkMeshIndices(mesh);
  OpenMeshPoly om;
  om.reserve(mesh.vertices.size(), mesh.faces.size() * 4, mesh.faces.size());
  std::vector<OpenMeshPoly::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& p : mesh.vertices) handles.push_back(om.add_vertex({p.x(), p.y(), p.z()}));
  std::vector<OpenMeshPoly::VertexHandle> corners;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Mesh::Face& face = mesh.faces[f];
    corners.clear();
    for (int k = 0; k < (Mesh::isTriangle(face) ? 3 : 4); ++k) corners.push_back(handles[face[k]]);
    // OpenMesh refuses faces that would make an edge or vertex non-manifold; dropping
    // them would silently change the face numbering, so refuse the whole mesh instead.
    if (!om.add_face(corners).is_valid()) {
      throwGeometryError("mesh face " + std::to_string(f) +
                         " makes an edge or vertex non-manifold (or repeats a vertex); "
                         "OBJ/PLY/OFF are written through OpenMesh, which needs a manifold mesh; "
                         "write STL instead");
    }
  }
  return om;
}

// OpenMesh writes to a string first, so that the header can be given the specimen name.
std::string writeThroughOpenMesh(const Mesh& mesh, const std::string& ext, OpenMesh::IO::Options flags,
                                 const std::string& what) {
  const OpenMeshPoly om = toOpenMesh(mesh);
  std::ostringstream buffer(std::ios::binary);
  buffer.imbue(std::locale::classic());
  if (!OpenMesh::IO::write_mesh(om, buffer, ext, flags, kAsciiDigits))
    throw Error(ErrorKind::Internal, "OpenMesh could not write the mesh as " + what);
  return std::move(buffer).str();
}

void writeAll(std::ostream& out, const std::string& bytes, const std::string& what) {
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(ErrorKind::Io, "writing the " + what + " stream failed");
}

}  // namespace

void writeObj(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  const std::string body = writeThroughOpenMesh(mesh, ".obj", OpenMesh::IO::Options::Default, "OBJ");
  writeAll(out, "# specimen: " + detail::specimenLabel(options) + "\n# units: mm\n" + body, "OBJ");
}

void writePly(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  OpenMesh::IO::Options flags = OpenMesh::IO::Options::Default;
  if (options.plyBinary) flags = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB;
  std::string bytes = writeThroughOpenMesh(mesh, ".ply", flags, "PLY");
  // The header is ASCII up to "end_header"; comments go right after the "format" line.
  const std::size_t formatLine = bytes.find("format ");
  const std::size_t afterFormat = formatLine == std::string::npos ? std::string::npos : bytes.find('\n', formatLine);
  if (afterFormat == std::string::npos) throw Error(ErrorKind::Internal, "OpenMesh wrote a PLY header without a format line");
  bytes.insert(afterFormat + 1, "comment specimen: " + detail::specimenLabel(options) + "\ncomment units: mm\n");
  writeAll(out, bytes, "PLY");
}

void writeOff(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  (void)options;  // OFF has no portable place for comments: readers differ on '#'
  writeAll(out, writeThroughOpenMesh(mesh, ".off", OpenMesh::IO::Options::Default, "OFF"), "OFF");
}

void writeObj(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { writeObj(mesh, out, options); });
}
void writePly(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { writePly(mesh, out, options); });
}
void writeOff(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { writeOff(mesh, out, options); });
}

}  // namespace bodymodel
