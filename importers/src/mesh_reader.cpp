// Mesh reader through assimp (see mesh_reader.hpp for what is kept and what is merged).
#include "bodymodel/importers/mesh_reader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <functional>
#include <fstream>
#include <istream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/input_file.hpp"
#include "child_guard.hpp"

namespace bodymodel {
namespace {
using detail::put;
using detail::take;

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

// --- PLY structure check ------------------------------------------------------------
// assimp 5.2's PLY reader reads past the end of a truncated or header-less binary PLY
// (found by fuzzing: a segfault). So PLY input is checked first: a complete header, known
// property types, and a binary body long enough for every element it declares.

std::size_t plyTypeSize(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct PlyProperty {
  std::size_t size = 0;       // scalar size, or the item size of a list
  std::size_t countSize = 0;  // > 0 for a list: the size of its count
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

void checkPlyStructure(const std::string& bytes, const std::string& source) {
  std::size_t at = 0, lineNumber = 0;
  std::string format;
  std::vector<PlyElement> elements;
  const auto fail = [&](const std::string& what) {
    throwInputError(SourceLocation{source, lineNumber, 0}, what);
  };
  for (;;) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) fail("PLY header without an 'end_header' line");
    std::string line = bytes.substr(at, end - at);
    at = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (lineNumber == 1) {
      if (keyword != "ply") fail("expected 'ply' on the first line");
    } else if (keyword == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail("unknown PLY format '" + format + "'; expected ascii, binary_little_endian or binary_big_endian");
    } else if (keyword == "element") {
      PlyElement element;
      long long count = -1;
      std::string extra;
      words >> element.name >> count;
      if (!words || count < 0 || (words >> extra)) fail("expected 'element NAME COUNT'");
      element.count = static_cast<std::size_t>(count);
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) fail("a PLY property before any element");
      std::string type;
      words >> type;
      PlyProperty property;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        property.countSize = plyTypeSize(countType);
        property.size = plyTypeSize(itemType);
        if (property.countSize == 0 || property.size == 0) fail("unknown PLY list types '" + countType + " " + itemType + "'");
      } else {
        property.size = plyTypeSize(type);
        if (property.size == 0) fail("unknown PLY property type '" + type + "'");
      }
      elements.back().properties.push_back(property);
    } else if (keyword == "end_header") {
      break;
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      fail("unknown PLY header line '" + keyword + "'");
    }
  }
  if (format.empty()) fail("PLY header without a 'format' line");
  lineNumber = 0;  // a binary body has no lines
  if (format == "ascii") return;  // assimp's ASCII parser checks its own bounds
  const bool bigEndian = format == "binary_big_endian";
  const auto readCount = [&](std::size_t size) {
    std::uint64_t value = 0;
    for (std::size_t b = 0; b < size; ++b) {
      const auto byte = static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + (bigEndian ? b : size - 1 - b)]));
      value = (value << 8) | byte;
    }
    return value;
  };
  for (const PlyElement& element : elements) {
    for (std::size_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.properties) {
        std::uint64_t length = property.size;
        if (property.countSize > 0) {
          if (bytes.size() - at < property.countSize) fail("binary PLY ends inside element '" + element.name + "' " + std::to_string(i));
          length = readCount(property.countSize) * property.size;
          at += property.countSize;
        }
        if (bytes.size() - at < length) fail("binary PLY ends inside element '" + element.name + "' " + std::to_string(i));
        at += static_cast<std::size_t>(length);
      }
    }
  }
}

// assimp takes "ply" in any case as the PLY magic (and then hangs on a malformed "Ply"
// header, found by fuzzing), so the structure check must see every spelling.
bool looksLikePly(const std::string& bytes) {
  if (bytes.size() < 3) return false;
  std::string head = bytes.substr(0, 3);
  for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return head == "ply";
}

// --- binary STL size check -----------------------------------------------------------
// assimp takes an STL as binary only when its size is exactly 84 + 50 × the triangle count
// of its header, and otherwise as ASCII, so a truncated binary STL is reported as "failed
// to determine STL storage representation". Said here instead: what the header promises and
// what the file holds.
constexpr std::size_t kStlHeaderBytes = 84;    // 80-byte header and the triangle count
constexpr std::size_t kStlTriangleBytes = 50;  // normal, three corners, attribute word
constexpr std::size_t kStlAsciiProbeBytes = 500;  // assimp's look for ASCII text

bool hasStlExtension(const std::string& extension) {
  std::string lower = extension;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == "stl" || lower == ".stl";
}

// ASCII STL as assimp sees it: "solid" after leading blanks; here also only text bytes in
// the first bytes, since many binary headers start with "solid" too.
bool looksLikeAsciiStl(std::string_view head) {
  const std::size_t start = head.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos || head.substr(start, 5) != "solid") return false;
  for (const char c : head.substr(0, kStlAsciiProbeBytes)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == 0 || byte > 127) return false;
  }
  return true;
}

// `head` holds the file's first bytes (at least kStlAsciiProbeBytes when the file has them).
void checkBinaryStlSize(std::string_view head, std::uint64_t fileSize, const std::string& source) {
  if (looksLikeAsciiStl(head)) return;  // assimp's ASCII reader checks its own syntax
  const SourceLocation where{source, 0, 0};
  if (fileSize < kStlHeaderBytes)
    throwInputError(where, "a binary STL of " + std::to_string(fileSize) + " bytes ends inside its " +
                               std::to_string(kStlHeaderBytes) +
                               "-byte header; expected a complete STL file (the file is truncated)");
  std::uint32_t promised = 0;
  for (int b = 3; b >= 0; --b) promised = (promised << 8) | static_cast<unsigned char>(head[80 + b]);
  const std::uint64_t expectedSize = kStlHeaderBytes + std::uint64_t{promised} * kStlTriangleBytes;
  if (fileSize == expectedSize) return;
  const std::uint64_t held = (fileSize - kStlHeaderBytes) / kStlTriangleBytes;
  const std::uint64_t partial = (fileSize - kStlHeaderBytes) % kStlTriangleBytes;
  std::string message = "a binary STL whose header promises " + std::to_string(promised) + " triangles (" +
                        std::to_string(expectedSize) + " bytes) holds " + std::to_string(held) + " whole triangles";
  if (partial > 0) message += " and " + std::to_string(partial) + " bytes of another";
  message += " (" + std::to_string(fileSize) + " bytes); ";
  message += fileSize < expectedSize ? "the file is truncated: copy or export it again"
                                     : "the file has bytes after its last triangle: export it again";
  throwInputError(where, message);
}

Mesh toMesh(const aiScene* scene, const Assimp::Importer& importer, const std::string& source) {
  if (scene == nullptr || scene->mRootNode == nullptr) throwImportError(source, importer.GetErrorString());
  Mesh mesh = MeshCollector(*scene, source).collect();
  if (mesh.faces.empty())
    throwInputError(SourceLocation{source, 0, 0}, "the file has no faces; expected a polygon mesh");
  return mesh;
}

// --- zip-based formats in a child process ------------------------------------------------
// assimp's zip reader (3MF) aborts the whole process on some damaged archives (an internal
// assertion, e.g. on an entry whose CRC-32 does not match; found by fuzzing) instead of
// reporting an error. Its zip library finds an archive by the directory at its end, so bytes
// in front of the archive do not stop it: every input that holds a zip record signature
// anywhere is imported in a forked child (child_guard.hpp), which sends the mesh back.
constexpr std::string_view kZipSignatures[] = {
    {"PK\x03\x04", 4},  // local file header
    {"PK\x01\x02", 4},  // central directory entry
    {"PK\x05\x06", 4},  // end of central directory
    {"PK\x06\x07", 4},  // zip64 end of central directory locator
};
constexpr std::size_t kZipSignatureSize = 4;

bool holdsZipSignature(std::string_view bytes) {
  for (const std::string_view signature : kZipSignatures)
    if (bytes.find(signature) != std::string_view::npos) return true;
  return false;
}

// The same over a file, read in blocks that overlap by less than a signature.
bool fileHoldsZipSignature(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string window;
  std::vector<char> block(1 << 20);
  while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0) {
    window.append(block.data(), static_cast<std::size_t>(in.gcount()));
    if (holdsZipSignature(window)) return true;
    window.erase(0, window.size() - std::min(window.size(), kZipSignatureSize - 1));
  }
  return false;
}


// A mesh as bytes for the trip from the child: counts, then the vertex and face arrays.
std::string encodeMesh(const Mesh& mesh) {
  std::string out;
  put(out, static_cast<std::uint64_t>(mesh.vertices.size()));
  put(out, static_cast<std::uint64_t>(mesh.faces.size()));
  for (const auto& v : mesh.vertices) put(out, v);
  for (const auto& f : mesh.faces) put(out, f);
  return out;
}

Mesh decodeMesh(std::string_view in, const std::string& source) {
  std::uint64_t vertices = 0, faces = 0;
  Mesh mesh;
  const bool ok = take(in, vertices) && take(in, faces) &&
                  in.size() == vertices * sizeof(Eigen::Vector3d) + faces * sizeof(Mesh::Face);
  if (!ok) throw Error(ErrorKind::Internal, "the mesh import child sent a malformed mesh", SourceLocation{source, 0, 0});
  mesh.vertices.resize(vertices);
  mesh.faces.resize(faces);
  for (auto& v : mesh.vertices) take(in, v);
  for (auto& f : mesh.faces) take(in, f);
  return mesh;
}

// Runs `import` here, or in a child when the input may be a zip archive.
Mesh importGuarded(const std::function<Mesh()>& import, bool mayBeZip, const std::string& source) {
  if (!mayBeZip) return import();
  const detail::ChildRead read{source, "assimp's mesh reader", "a valid 3MF (zip) or other mesh file"};
  return decodeMesh(detail::runInChild([&] { return encodeMesh(import()); }, read), source);
}

}  // namespace

Mesh readMesh(const std::filesystem::path& path) {
  requireInputFile(path, kMaxMeshBytes);
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throwInputError(SourceLocation{path.string(), 0, 0}, "the file is empty; expected a mesh");
  {
    std::ifstream in(path, std::ios::binary);
    std::string head(kStlAsciiProbeBytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && hasStlExtension(path.extension().string())) checkBinaryStlSize(head, size, path.string());
    if (looksLikePly(head)) {
      in.clear();
      in.seekg(0);
      checkPlyStructure(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), path.string());
    }
  }
  auto import = [&] {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), kImportFlags);
    return toMesh(scene, importer, path.string());
  };
  return importGuarded(import, fileHoldsZipSignature(path), path.string());
}

Mesh readMesh(std::istream& in, const std::string& formatHint, const std::string& sourceName) {
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throwInputError(SourceLocation{sourceName, 0, 0}, "the input is empty; expected a mesh");
  if (looksLikePly(bytes)) checkPlyStructure(bytes, sourceName);
  if (hasStlExtension(formatHint)) checkBinaryStlSize(bytes, bytes.size(), sourceName);
  auto import = [&] {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, formatHint.c_str());
    return toMesh(scene, importer, sourceName);
  };
  return importGuarded(import, holdsZipSignature(bytes), sourceName);
}

}  // namespace bodymodel
