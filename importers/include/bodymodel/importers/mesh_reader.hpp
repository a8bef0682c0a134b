#pragma once
// Reads a polygon mesh from any exchange format assimp knows (OBJ, PLY, OFF, STL, 3MF,
// glTF/GLB, ...) into a bodymodel::Mesh, for `bodymodel inspect` and for round-trip tests.
//
//  - Vertices at exactly the same position are merged (STL stores every triangle's corners
//    separately, and assimp unshares OBJ corners), in first-use order; unused vertices are
//    dropped.
//  - Triangles and quads are kept as they are in the file; faces with more than four corners
//    are split into a fan of triangles from their first corner; points and lines are ignored.
//  - Node transforms (glTF, 3MF) are applied; every mesh of the file lands in one Mesh.
//  - Coordinates pass through assimp's float32, so they keep about 7 significant digits.
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bodymodel/mesh.hpp"

namespace bodymodel {

// Throws bodymodel::Error: Io when the file cannot be opened, Input when it is empty, not a
// mesh format assimp can read, malformed (naming the line when assimp reports one) or has
// no faces.
Mesh readMesh(const std::filesystem::path& path);

// The same from bytes in a stream. formatHint is the file extension without the dot ("stl",
// "obj", ...), or empty to let assimp guess from the content; sourceName names the input in
// error messages. Formats that refer to sibling files (.gltf + .bin) need the path version.
Mesh readMesh(std::istream& in, const std::string& formatHint, const std::string& sourceName = "<stream>");

}  // namespace bodymodel
