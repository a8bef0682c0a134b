#pragma once
// Reading back what the writers put on disk, to verify a file before it is committed (private
// to the exporters layer). These readers know only the files bodymodel writes (the layouts of
// mesh_writers.hpp and cad_writers.hpp) and are strict about them: a short, truncated or
// altered file is an Io error naming it, never a partial mesh. They are far cheaper than a
// general reader (assimp needs ~90 ms and a child process for the sample's print.3mf).
#include <filesystem>
#include <future>
#include <map>
#include <mutex>
#include <string_view>
#include <utility>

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

// The validations of the meshes written files hold, computed from the files read back, but for
// the self-intersection finding, taken from `inMemory` (the same faces, as expectSameMesh proved;
// the test costs ~0.2 s on a print mesh and is not repeated on the float32 copy). Files that
// hold the same mesh share one computation: a file whose faces matched `mesh` corner by corner
// and that has as many vertices holds that mesh up to the numbering of its vertices (print.stl
// and print.3mf), and no figure depends on the numbering. `layout` tells files apart that hold
// `mesh` otherwise: its faces split or not, its positions float32 or decimal (ASCII STL).
// Safe to call from several threads: the first caller for a mesh computes its validation, the
// others get the future of it at once and need not wait while they have other files to write.
enum class MeshLayout { Faces, Float32Triangles, DecimalTriangles };

class WrittenMeshValidations {
 public:
  std::shared_future<MeshValidation> of(const Mesh& written, const Mesh& mesh, MeshLayout layout,
                                        const MeshValidation& inMemory);

 private:
  std::mutex mutex_;
  std::map<std::pair<const Mesh*, MeshLayout>, std::shared_future<MeshValidation>> computed_;
};

// STEP: starts with "ISO-10303-21;" and ends with "END-ISO-10303-21;". IGES: 80-column records
// whose terminate record counts as many records as the file holds. Io error naming the file.
void checkWrittenStep(const std::filesystem::path& file);
void checkWrittenIges(const std::filesystem::path& file);

// The file holds exactly `contents`.
void checkWrittenText(const std::filesystem::path& file, std::string_view contents);

}  // namespace bodymodel::detail
