#pragma once
// Mesh writers: OBJ, PLY, OFF (through OpenMesh), STL (binary and ASCII), 3MF (zlib) and
// glTF 2.0 (through assimp). Coordinates are written as given, in millimetres. The same mesh and
// options always give the same bytes (no timestamps, fixed number formatting).
//
// Face handling per format:
//  - OBJ, PLY, OFF keep quads as quads and keep the vertex and face order of the Mesh;
//  - STL, 3MF, glTF are triangle formats: each quad (a, b, c, d) becomes the triangles
//    (a, b, c) and (a, c, d), always split along the a–c diagonal.
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bodymodel/mesh.hpp"

namespace bodymodel {

struct MeshWriteOptions {
  std::string specimen;   // named in the file's header or comments; empty → "bodymodel mesh"
  bool stlBinary = true;  // .stl: binary (true) or ASCII (false)
  bool plyBinary = true;  // .ply: binary little-endian (true) or ASCII (false)
  int threads = 0;        // .3mf: 1 writes on the caller's thread only; otherwise a large mesh is
                          // formatted and checksummed on two (the same bytes either way)
};

// Each writer throws bodymodel::Error: Io when the file cannot be written (naming the path),
// Geometry when the mesh cannot be expressed (a face refers to a missing vertex, or a
// non-manifold face that OpenMesh refuses for OBJ/PLY/OFF).
void writeObj(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void writeObj(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

void writePly(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void writePly(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

void writeOff(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void writeOff(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

// Binary: 80-byte header naming the specimen, float32 facet normals from each triangle.
// ASCII: "solid NAME" ... "endsolid NAME".
void writeStl(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void writeStl(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

// 3MF: a zip package (entry dates fixed at 1980-01-01, so the bytes are reproducible) of
// one object in millimetres, float32 coordinates written to read back exactly.
void write3mf(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void write3mf(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

// glTF 2.0: .gltf (JSON) with a sibling .bin buffer named after the file; or .glb (one
// binary file, also to a stream). Positions are float32 millimetres (glTF's own unit is
// the metre: scale by 0.001 in a viewer that assumes metres).
void writeGltf(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});
void writeGlb(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options = {});
void writeGlb(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

// Dispatches on the extension (case-insensitive): .obj .ply .off .stl .3mf .gltf .glb.
// An unknown extension is an Input error naming the path.
void writeMesh(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

}  // namespace bodymodel
