// Mesh reader through assimp (see mesh_reader.hpp for what is kept and what is merged).
#include "bodymodel/importers/mesh_reader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <bit>
#include <cstdint>
#include <istream>
#include <iterator>
#include <regex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace {

// ValidateDataStructure rejects scenes with out-of-range indices, which garbage input can
// produce; no other post-processing, so quads stay quads and degenerate faces stay visible.
constexpr unsigned kImportFlags = aiProcess_ValidateDataStructure;

// Exact-position key for merging vertices (-0 and +0 are the same position).
struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};
PositionKey keyOf(const aiVector3D& p) {
  const auto bitsOf = [](ai_real v) {
    const float f = static_cast<float>(v) == 0.0f ? 0.0f : static_cast<float>(v);
    return std::bit_cast<std::uint32_t>(f);
  };
  return {{bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)}};
}

class MeshCollector {
 public:
  MeshCollector(const aiScene& scene, std::string source) : scene_(scene), source_(std::move(source)) {}

  Mesh collect() {
    collectNode(*scene_.mRootNode, aiMatrix4x4());
    if (!anyMeshReferenced_) {  // some importers leave meshes outside the node tree
      for (unsigned m = 0; m < scene_.mNumMeshes; ++m) addMesh(*scene_.mMeshes[m], aiMatrix4x4());
    }
    return std::move(mesh_);
  }

 private:
  void collectNode(const aiNode& node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      if (node.mMeshes[i] >= scene_.mNumMeshes) continue;
      anyMeshReferenced_ = true;
      addMesh(*scene_.mMeshes[node.mMeshes[i]], transform);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
      if (node.mChildren[c] != nullptr) collectNode(*node.mChildren[c], transform);
  }

  std::uint32_t vertexIndex(const aiVector3D& p) {
    const auto [it, inserted] = index_.try_emplace(keyOf(p), static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.emplace_back(p.x, p.y, p.z);
    return it->second;
  }

  void addMesh(const aiMesh& in, const aiMatrix4x4& transform) {
    std::vector<std::uint32_t> corners;
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices < 3) continue;  // points and lines
      corners.clear();
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= in.mNumVertices)  // ValidateDataStructure should prevent this
          throwInputError(SourceLocation{source_, 0, 0}, "a face refers to vertex " + std::to_string(face.mIndices[k]) +
                                                              " of a mesh with " + std::to_string(in.mNumVertices) +
                                                              " vertices; expected indices in range");
        corners.push_back(vertexIndex(transform * in.mVertices[face.mIndices[k]]));
      }
      if (corners.size() <= 4) {
        mesh_.faces.push_back({corners[0], corners[1], corners[2], corners.size() == 4 ? corners[3] : Mesh::kNone});
      } else {
        for (std::size_t k = 1; k + 1 < corners.size(); ++k)
          mesh_.faces.push_back({corners[0], corners[k], corners[k + 1], Mesh::kNone});
      }
    }
  }

  const aiScene& scene_;
  std::string source_;
  Mesh mesh_;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index_;
  bool anyMeshReferenced_ = false;
};

// assimp's messages sometimes carry "line N"; lift it into the error's location.
[[noreturn]] void throwImportError(const std::string& source, const std::string& assimpMessage) {
  SourceLocation where{source, 0, 0};
  static const std::regex lineNumber(R"(line[ :#]*(\d+))", std::regex::icase);
  std::smatch match;
  if (std::regex_search(assimpMessage, match, lineNumber)) where.line = std::stoul(match[1].str());
  std::string message = assimpMessage.empty() ? std::string("unknown error") : assimpMessage;
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  throwInputError(where, "not a readable mesh file (" + message +
                             "); expected OBJ, PLY, OFF, STL, 3MF, glTF/GLB or another format assimp reads");
}

Mesh toMesh(const aiScene* scene, const Assimp::Importer& importer, const std::string& source) {
  if (scene == nullptr || scene->mRootNode == nullptr) throwImportError(source, importer.GetErrorString());
  Mesh mesh = MeshCollector(*scene, source).collect();
  if (mesh.faces.empty())
    throwInputError(SourceLocation{source, 0, 0}, "the file has no faces; expected a polygon mesh");
  return mesh;
}

}  // namespace

Mesh readMesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throwIoError(path.string(), "cannot open the file (no such file)");
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throwInputError(SourceLocation{path.string(), 0, 0}, "the file is empty; expected a mesh");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), kImportFlags);
  return toMesh(scene, importer, path.string());
}

Mesh readMesh(std::istream& in, const std::string& formatHint, const std::string& sourceName) {
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throwInputError(SourceLocation{sourceName, 0, 0}, "the input is empty; expected a mesh");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, formatHint.c_str());
  return toMesh(scene, importer, sourceName);
}

}  // namespace bodymodel
