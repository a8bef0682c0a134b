#pragma once
// Helpers shared by the mesh writers (private to the exporters layer).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/mesh.hpp"

namespace bodymodel::detail {

// Throws a Geometry error when a face refers to a vertex the mesh does not have, or
// repeats a corner slot with kNone in the first three slots.
void checkMeshIndices(const Mesh& mesh);

// The specimen name to put in headers: options.specimen, or "bodymodel mesh" when empty,
// with line breaks and non-printable bytes replaced by spaces.
std::string specimenLabel(const MeshWriteOptions& options);

// Triangles of the mesh, quads (a, b, c, d) split into (a, b, c) and (a, c, d).
std::vector<std::array<std::uint32_t, 3>> splitIntoTriangles(const Mesh& mesh);

}  // namespace bodymodel::detail
