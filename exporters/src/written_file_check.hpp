#pragma once
// Reading back what the writers put on disk, to verify a file before it is committed (private
// to the exporters layer). These readers know only the files bodymodel writes (the layouts of
// mesh_writers.hpp and cad_writers.hpp) and are strict about them: a short, truncated or
// altered file is an Io error naming it, never a partial mesh. They are far cheaper than a
// general reader (assimp needs ~90 ms and a child process for the sample's print.3mf).
#include <filesystem>
#include <string_view>

#include "bodymodel/mesh.hpp"
#include "bodymodel/mesh_validation.hpp"

namespace bodymodel::detail {

// The mesh a file holds, picked by its extension (.obj .ply .off .stl .3mf .gltf .glb): faces as
// the format stores them (triangle formats: triangles), positions as stored. STL has no shared
// vertices: its corners are merged by exact position, in first-use order.
Mesh readWrittenMesh(const std::filesystem::path& file);

// Checks that `written` (read back from `file`) is `mesh` as the format holds it: the same
// faces (quads split along a–c in triangle formats) in the same order, every corner at the
// position the writer stored (float32, or 10 significant digits for ASCII STL), and for
// indexed formats the same vertices. Throws an Io error naming the file at the first difference.
void expectSameMesh(const Mesh& written, const Mesh& mesh, const std::filesystem::path& file);

// The validation of the mesh a written file holds (`written`, read back, which expectSameMesh
// proved to be `mesh` as the format holds it): counts and topology are `inMemory`'s (the same
// faces), degenerate faces, volume, area, edges and box come from the positions as the file
// holds them (float32, or decimal text), and the self-intersection finding is `inMemory`'s
// (the test costs ~0.1 s on a print mesh and is not repeated on the copy). Each file has its
// own: files of one mesh hold its positions rounded differently (print.stl float32, print.3mf
// 10 digits; low.ply float32, low.obj decimal text of those).
MeshValidation writtenMeshValidation(const Mesh& written, const Mesh& mesh, const MeshValidation& inMemory);

// STEP: starts with "ISO-10303-21;" and ends with "END-ISO-10303-21;". IGES: 80-column records
// whose terminate record counts as many records as the file holds. Io error naming the file.
void checkWrittenStep(const std::filesystem::path& file);
void checkWrittenIges(const std::filesystem::path& file);

// The file holds exactly `contents`.
void checkWrittenText(const std::filesystem::path& file, std::string_view contents);

}  // namespace bodymodel::detail
