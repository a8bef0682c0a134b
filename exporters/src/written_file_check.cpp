// Read-back checks of written files (see written_file_check.hpp).
#include "written_file_check.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/text_file.hpp"
#include "mesh_writers_common.hpp"

namespace bodymodel::detail {
namespace {
namespace fs = std::filesystem;

[[noreturn]] void unlike(const fs::path& file, const std::string& what) {
  errno = 0;  // only a full disk is a reason here, not what the reading set
  throwIoError(file.string(), "the file as written is not what was meant: " + what + writeFailureReason(file));
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) unlike(file, "it cannot be read back");
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) unlike(file, "it cannot be read back");
  return bytes;
}

// The first `head` and last `tail` bytes of a file, and its size.
struct FileEnds {
  std::string head, tail;
  std::size_t size = 0;
};

FileEnds fileEnds(const fs::path& file, std::size_t head, std::size_t tail) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) unlike(file, "it cannot be read back");
  FileEnds ends;
  ends.size = static_cast<std::size_t>(in.tellg());
  ends.head.resize(std::min(head, ends.size));
  in.seekg(0);
  in.read(ends.head.data(), static_cast<std::streamsize>(ends.head.size()));
  ends.tail.resize(std::min(tail, ends.size));
  in.seekg(static_cast<std::streamoff>(ends.size - ends.tail.size()));
  in.read(ends.tail.data(), static_cast<std::streamsize>(ends.tail.size()));
  if (!in) unlike(file, "it cannot be read back");
  return ends;
}

template <typename T>
T take(std::string_view bytes, std::size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof(T));
  return value;
}

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool triangleFormat(const std::string& ext) { return ext == ".stl" || ext == ".3mf" || ext == ".gltf" || ext == ".glb"; }

// Whitespace-separated words of a text, with the numbers they hold.
class Words {
 public:
  Words(std::string_view text, const fs::path& file) : text_(text), file_(file) {}
  bool done() {
    skipSpace();
    return at_ == text_.size();
  }
  std::string_view word() {
    skipSpace();
    const std::size_t start = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    if (start == at_) unlike(file_, "it ends early");
    return text_.substr(start, at_ - start);
  }
  template <typename T>
  T number() {
    const std::string_view w = word();
    T value{};
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (ec != std::errc() || end != w.data() + w.size()) unlike(file_, fmt::format("'{}' where a number belongs", w));
    return value;
  }
  void restOfLine() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }

 private:
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  std::string_view text_;
  const fs::path& file_;
  std::size_t at_ = 0;
};

Mesh::Face face(const std::vector<std::uint32_t>& corners, const fs::path& file) {
  if (corners.size() != 3 && corners.size() != 4) unlike(file, fmt::format("a face of {} corners", corners.size()));
  return {corners[0], corners[1], corners[2], corners.size() == 4 ? corners[3] : Mesh::kNone};
}

// `faces` ASCII face lists (a count, then that many vertex indices), and nothing after them:
// the end of an OFF and of an ASCII PLY.
void readFaceLists(Words& words, std::size_t faces, const fs::path& file, Mesh& mesh) {
  std::vector<std::uint32_t> corners;
  for (std::size_t f = 0; f < faces; ++f) {
    corners.resize(std::min<std::size_t>(words.number<std::size_t>(), 5));
    for (auto& c : corners) c = words.number<std::uint32_t>();
    mesh.faces.push_back(face(corners, file));
  }
  if (!words.done()) unlike(file, "more than its header lists");
}

// STL corners merged by exact position (+0 and -0 alike).
class CornerMerger {
 public:
  CornerMerger(Mesh& mesh, std::size_t expectedVertices) : mesh_(mesh) {
    index_.reserve(expectedVertices);
    mesh_.vertices.reserve(expectedVertices);
  }
  std::uint32_t index(const Eigen::Vector3d& p) {
    const Key key{bits(p.x()), bits(p.y()), bits(p.z())};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (std::uint64_t b : k) h = (h ^ b) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  static std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v); }
  Mesh& mesh_;
  std::unordered_map<Key, std::uint32_t, Hash> index_;
};

Mesh readStl(const std::string& bytes, const fs::path& file) {
  Mesh mesh;
  CornerMerger merger(mesh, bytes.size() / 100);
  if (bytes.rfind("solid", 0) == 0) {  // ASCII: the binary header never starts so
    Words words(bytes, file);
    words.word();
    words.restOfLine();
    std::vector<std::uint32_t> corners;
    for (;;) {
      const std::string_view w = words.word();
      if (w == "endsolid") break;
      if (w == "vertex") {
        const double x = words.number<double>(), y = words.number<double>(), z = words.number<double>();
        corners.push_back(merger.index({x, y, z}));
      } else if (w == "endfacet") {
        if (corners.size() != 3) unlike(file, "a facet without three vertices");
        mesh.faces.push_back(face(corners, file));
        corners.clear();
      } else if (w == "normal") {
        for (int k = 0; k < 3; ++k) words.number<double>();
      }
    }
    return mesh;
  }
  if (bytes.size() < 84) unlike(file, fmt::format("{} bytes, shorter than a binary STL header", bytes.size()));
  const auto count = take<std::uint32_t>(bytes, 80);
  if (bytes.size() != 84 + 50ull * count)
    unlike(file, fmt::format("{} bytes, but its header promises {} triangles ({} bytes)", bytes.size(), count, 84 + 50ull * count));
  mesh.faces.reserve(count);
  std::vector<std::uint32_t> corners;  // of one triangle; one buffer for all
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t at = 84 + 50 * t + 12;
    corners.clear();
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t c = at + 12 * k;
      corners.push_back(merger.index({take<float>(bytes, c), take<float>(bytes, c + 4), take<float>(bytes, c + 8)}));
    }
    mesh.faces.push_back(face(corners, file));
  }
  return mesh;
}

Mesh readObj(const std::string& text, const fs::path& file) {
  Mesh mesh;
  Words words(text, file);
  std::vector<std::uint32_t> corners;
  while (!words.done()) {
    const std::string_view w = words.word();
    if (w == "v") {
      const double x = words.number<double>(), y = words.number<double>(), z = words.number<double>();
      mesh.vertices.emplace_back(x, y, z);
      continue;
    }
    if (w != "f") {
      words.restOfLine();
      continue;
    }
    corners.clear();
    std::size_t lineEnd = text.find('\n', static_cast<std::size_t>(w.data() - text.data()));
    if (lineEnd == std::string::npos) lineEnd = text.size();
    for (std::string_view rest(w.data() + 1, text.data() + lineEnd - (w.data() + 1)); !rest.empty();) {
      const std::size_t start = rest.find_first_not_of(" \t\r");
      if (start == std::string_view::npos) break;
      rest.remove_prefix(start);
      const std::size_t end = std::min(rest.find_first_of(" \t\r"), rest.size());
      const std::string_view corner = rest.substr(0, std::min(rest.find('/'), end));
      std::uint32_t index = 0;
      const auto [stop, ec] = std::from_chars(corner.data(), corner.data() + corner.size(), index);
      if (ec != std::errc() || stop != corner.data() + corner.size() || index == 0) unlike(file, "a face corner that is no index");
      corners.push_back(index - 1);
      rest.remove_prefix(end);
    }
    mesh.faces.push_back(face(corners, file));
    words.restOfLine();
  }
  return mesh;
}

Mesh readOff(const std::string& text, const fs::path& file) {
  Words words(text, file);
  if (words.word() != "OFF") unlike(file, "no OFF header");
  const auto vertices = words.number<std::size_t>(), faces = words.number<std::size_t>();
  words.number<std::size_t>();
  Mesh mesh;
  for (std::size_t i = 0; i < vertices; ++i) {
    const double x = words.number<double>(), y = words.number<double>(), z = words.number<double>();
    mesh.vertices.emplace_back(x, y, z);
  }
  readFaceLists(words, faces, file, mesh);
  return mesh;
}

// PLY as OpenMesh writes it: vertices of float (or double) x, y, z; faces as a list of uchar
// count and int indices; binary little-endian or ASCII.
Mesh readPly(const std::string& bytes, const fs::path& file) {
  const std::size_t headerEnd = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || headerEnd == std::string::npos) unlike(file, "no complete PLY header");
  Words header(std::string_view(bytes).substr(0, headerEnd), file);
  bool binary = false;
  std::size_t vertices = 0, faces = 0, vertexSize = 0;
  struct Coordinate {
    std::size_t offset = 0, index = 0;  // in a binary vertex's bytes, among an ASCII vertex's numbers
    bool isDouble = false;
  };
  std::vector<Coordinate> xyz;
  std::size_t vertexProperties = 0;
  std::string element;
  while (!header.done()) {
    const std::string_view w = header.word();
    if (w == "format") {
      binary = header.word() == "binary_little_endian";
    } else if (w == "element") {
      element = std::string(header.word());
      (element == "vertex" ? vertices : faces) = header.number<std::size_t>();
    } else if (w == "property" && element == "vertex") {
      const std::string_view type = header.word();
      const std::string_view name = header.word();
      const bool isDouble = type == "double" || type == "float64";
      if (!isDouble && type != "float" && type != "float32") unlike(file, "a vertex property that is no float");
      if (name == "x" || name == "y" || name == "z") xyz.push_back({vertexSize, vertexProperties, isDouble});
      vertexSize += isDouble ? 8 : 4;
      ++vertexProperties;
    }
    header.restOfLine();
  }
  if (xyz.size() != 3) unlike(file, "vertices without x, y and z");
  Mesh mesh;
  mesh.vertices.reserve(vertices);
  std::vector<std::uint32_t> corners;
  const std::size_t body = headerEnd + 11;
  if (!binary) {
    Words words(std::string_view(bytes).substr(body), file);
    for (std::size_t i = 0; i < vertices; ++i) {
      std::vector<double> values(vertexProperties);
      for (auto& v : values) v = words.number<double>();
      mesh.vertices.emplace_back(values[xyz[0].index], values[xyz[1].index], values[xyz[2].index]);
    }
    readFaceLists(words, faces, file, mesh);
    return mesh;
  }
  std::size_t at = body;
  if (bytes.size() < at + vertices * vertexSize) unlike(file, "it ends inside its vertices");
  const auto coordinate = [&](std::size_t base, const Coordinate& c) {
    return c.isDouble ? take<double>(bytes, base + c.offset) : static_cast<double>(take<float>(bytes, base + c.offset));
  };
  for (std::size_t i = 0; i < vertices; ++i, at += vertexSize)
    mesh.vertices.emplace_back(coordinate(at, xyz[0]), coordinate(at, xyz[1]), coordinate(at, xyz[2]));
  for (std::size_t f = 0; f < faces; ++f) {
    if (at >= bytes.size()) unlike(file, "it ends inside its faces");
    corners.resize(static_cast<unsigned char>(bytes[at++]));
    if (bytes.size() < at + 4 * corners.size()) unlike(file, "it ends inside its faces");
    for (auto& c : corners) {
      c = take<std::uint32_t>(bytes, at);
      at += 4;
    }
    mesh.faces.push_back(face(corners, file));
  }
  if (at != bytes.size()) unlike(file, "more bytes than its header lists");
  return mesh;
}

// The inflated, CRC-checked contents of one entry of a zip archive.
std::string zipEntry(const std::string& zip, std::string_view name, const fs::path& file) {
  if (zip.size() < 22 || take<std::uint32_t>(zip, zip.size() - 22) != 0x06054b50u) unlike(file, "no zip end record");
  const std::size_t entries = take<std::uint16_t>(zip, zip.size() - 12);
  std::size_t at = take<std::uint32_t>(zip, zip.size() - 6);
  for (std::size_t e = 0; e < entries; ++e) {
    if (at + 46 > zip.size() || take<std::uint32_t>(zip, at) != 0x02014b50u) unlike(file, "a damaged zip directory");
    const auto crc = take<std::uint32_t>(zip, at + 16);
    const std::size_t packed = take<std::uint32_t>(zip, at + 20), size = take<std::uint32_t>(zip, at + 24);
    const std::size_t nameLength = take<std::uint16_t>(zip, at + 28);
    const std::size_t skip = nameLength + take<std::uint16_t>(zip, at + 30) + take<std::uint16_t>(zip, at + 32);
    const std::size_t local = take<std::uint32_t>(zip, at + 42);
    if (at + 46 + nameLength > zip.size()) unlike(file, "a damaged zip directory");
    if (std::string_view(zip).substr(at + 46, nameLength) != name) {
      at += 46 + skip;
      continue;
    }
    if (local + 30 > zip.size()) unlike(file, "a damaged zip entry");
    const std::size_t data = local + 30 + take<std::uint16_t>(zip, local + 26) + take<std::uint16_t>(zip, local + 28);
    if (data + packed > zip.size()) unlike(file, "a zip entry cut short");
    std::string out(size, '\0');
    z_stream z{};
    if (inflateInit2(&z, -15) != Z_OK) throw Error(ErrorKind::Internal, "zlib: inflateInit2 failed");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(zip.data() + data));
    z.avail_in = static_cast<uInt>(packed);
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int status = inflate(&z, Z_FINISH);
    const std::size_t produced = z.total_out;
    inflateEnd(&z);
    if (status != Z_STREAM_END || produced != size ||
        crc32(0, reinterpret_cast<const Bytef*>(out.data()), static_cast<uInt>(out.size())) != crc)
      unlike(file, fmt::format("its zip entry {} does not inflate to what its directory lists", name));
    return out;
  }
  unlike(file, fmt::format("no {} in the package", name));
}

// The number in attribute `name`="..." of the element text `element`.
template <typename T>
T attribute(std::string_view element, std::string_view name, const fs::path& file) {
  const std::string key = " " + std::string(name) + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string_view::npos) unlike(file, fmt::format("an element without {}", name));
  const char* start = element.data() + at + key.size();
  T value{};
  const auto [end, ec] = std::from_chars(start, element.data() + element.size(), value);
  if (ec != std::errc() || *end != '"') unlike(file, fmt::format("a bad {} value", name));
  return value;
}

Mesh read3mf(const std::string& bytes, const fs::path& file) {
  const std::string xml = zipEntry(bytes, "3D/3dmodel.model", file);
  if (xml.find("</model>") == std::string::npos) unlike(file, "its model is cut short");
  Mesh mesh;
  const std::string_view text(xml);
  for (std::size_t at = text.find("<vertex "); at != std::string_view::npos; at = text.find("<vertex ", at + 1)) {
    const std::string_view element = text.substr(at, text.find("/>", at) - at);
    mesh.vertices.emplace_back(attribute<double>(element, "x", file), attribute<double>(element, "y", file),
                               attribute<double>(element, "z", file));
  }
  for (std::size_t at = text.find("<triangle "); at != std::string_view::npos; at = text.find("<triangle ", at + 1)) {
    const std::string_view element = text.substr(at, text.find("/>", at) - at);
    mesh.faces.push_back({attribute<std::uint32_t>(element, "v1", file), attribute<std::uint32_t>(element, "v2", file),
                          attribute<std::uint32_t>(element, "v3", file), Mesh::kNone});
  }
  return mesh;
}

// glTF 2.0 as assimp writes it: triangle primitives with float32 POSITION and uint indices.
Mesh readGltfScene(const nlohmann::json& gltf, const std::vector<std::string_view>& buffers, const fs::path& file) {
  const auto view = [&](const nlohmann::json& accessor, std::size_t itemSize) {
    const auto& bufferView = gltf.at("bufferViews").at(accessor.at("bufferView").get<std::size_t>());
    const std::string_view buffer = buffers.at(bufferView.at("buffer").get<std::size_t>());
    const std::size_t offset = bufferView.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
    const std::size_t size = accessor.at("count").get<std::size_t>() * itemSize;
    if (offset + size > buffer.size() || size > bufferView.at("byteLength").get<std::size_t>())
      unlike(file, "an accessor beyond its buffer");
    return buffer.substr(offset, size);
  };
  Mesh mesh;
  for (const auto& gltfMesh : gltf.at("meshes")) {
    for (const auto& primitive : gltfMesh.at("primitives")) {
      if (primitive.value("mode", 4) != 4) unlike(file, "a primitive that is no triangle list");
      const auto& positions = gltf.at("accessors").at(primitive.at("attributes").at("POSITION").get<std::size_t>());
      if (positions.at("componentType") != 5126 || positions.at("type") != "VEC3") unlike(file, "positions that are no float32");
      const std::string_view xyz = view(positions, 12);
      const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
      for (std::size_t at = 0; at < xyz.size(); at += 12)
        mesh.vertices.emplace_back(take<float>(xyz, at), take<float>(xyz, at + 4), take<float>(xyz, at + 8));
      const auto& indices = gltf.at("accessors").at(primitive.at("indices").get<std::size_t>());
      const int type = indices.at("componentType").get<int>();
      const std::size_t width = type == 5125 ? 4 : type == 5123 ? 2 : type == 5121 ? 1 : 0;
      if (width == 0 || indices.at("count").get<std::size_t>() % 3 != 0) unlike(file, "indices that are no triangles");
      const std::string_view data = view(indices, width);
      const auto index = [&](std::size_t i) -> std::uint32_t {
        if (width == 4) return take<std::uint32_t>(data, 4 * i);
        if (width == 2) return take<std::uint16_t>(data, 2 * i);
        return static_cast<unsigned char>(data[i]);
      };
      for (std::size_t i = 0; i + 2 < data.size() / width; i += 3)
        mesh.faces.push_back({first + index(i), first + index(i + 1), first + index(i + 2), Mesh::kNone});
    }
  }
  return mesh;
}

Mesh readGltf(const std::string& text, const fs::path& file) {
  const nlohmann::json gltf = nlohmann::json::parse(text, nullptr, false);
  if (gltf.is_discarded()) unlike(file, "its JSON does not parse");
  std::vector<std::string> data;
  for (const auto& buffer : gltf.at("buffers")) {
    const fs::path bin = file.parent_path() / buffer.at("uri").get<std::string>();
    data.push_back(readAll(bin));
    if (data.back().size() != buffer.at("byteLength").get<std::size_t>())
      unlike(bin, fmt::format("{} bytes, but {} lists {}", data.back().size(), file.filename().string(),
                              buffer.at("byteLength").get<std::size_t>()));
  }
  return readGltfScene(gltf, {data.begin(), data.end()}, file);
}

Mesh readGlb(const std::string& bytes, const fs::path& file) {
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0 || take<std::uint32_t>(bytes, 8) != bytes.size())
    unlike(file, "its GLB header does not give its length");
  const std::size_t jsonLength = take<std::uint32_t>(bytes, 12);
  if (20 + jsonLength > bytes.size()) unlike(file, "its JSON chunk is cut short");
  const nlohmann::json gltf = nlohmann::json::parse(bytes.substr(20, jsonLength), nullptr, false);
  if (gltf.is_discarded()) unlike(file, "its JSON does not parse");
  const std::size_t bin = 20 + jsonLength;
  if (bin + 8 > bytes.size() || bin + 8 + take<std::uint32_t>(bytes, bin) > bytes.size()) unlike(file, "its buffer is cut short");
  return readGltfScene(gltf, {std::string_view(bytes).substr(bin + 8, take<std::uint32_t>(bytes, bin))}, file);
}

}  // namespace

Mesh readWrittenMesh(const fs::path& file) {
  const std::string ext = lowerExtension(file);
  const std::string bytes = readAll(file);
  try {
    if (ext == ".stl") return readStl(bytes, file);
    if (ext == ".obj") return readObj(bytes, file);
    if (ext == ".off") return readOff(bytes, file);
    if (ext == ".ply") return readPly(bytes, file);
    if (ext == ".3mf") return read3mf(bytes, file);
    if (ext == ".gltf") return readGltf(bytes, file);
    if (ext == ".glb") return readGlb(bytes, file);
  } catch (const nlohmann::json::exception& e) {
    unlike(file, std::string("its glTF JSON lacks what it needs (") + e.what() + ")");
  } catch (const std::out_of_range&) {
    unlike(file, "an index beyond its lists");
  }
  throw Error(ErrorKind::Internal, "no read-back check for " + file.string());
}

void expectSameMesh(const Mesh& written, const Mesh& mesh, const fs::path& file) {
  const std::string ext = lowerExtension(file);
  const bool triangles = triangleFormat(ext);
  const bool indexed = ext != ".stl";
  // ASCII STL and 3MF write 10 significant digits of the double; the binary formats float32.
  const bool tenDigits = ext == ".3mf" || (ext == ".stl" && fileEnds(file, 5, 0).head == "solid");
  const std::size_t expectedFaces = triangles ? mesh.triangleCount() : mesh.faces.size();
  const char* faceWord = triangles ? "triangles" : "faces";
  if (written.faces.size() != expectedFaces)
    unlike(file, fmt::format("it holds {} {}, expected {}", written.faces.size(), faceWord, expectedFaces));
  if (indexed && written.vertices.size() != mesh.vertices.size())
    unlike(file, fmt::format("it holds {} vertices, expected {}", written.vertices.size(), mesh.vertices.size()));
  const auto samePosition = [&](const Eigen::Vector3d& got, const Eigen::Vector3d& meant) {
    for (int k = 0; k < 3; ++k) {
      const bool same = tenDigits ? std::abs(got[k] - meant[k]) <= 1e-9 * std::abs(meant[k])
                                  : static_cast<float>(got[k]) == static_cast<float>(meant[k]);
      if (!same) return false;
    }
    return true;
  };
  const auto expected = triangles ? splitIntoTriangles(mesh) : std::vector<std::array<std::uint32_t, 3>>{};
  for (std::size_t f = 0; f < written.faces.size(); ++f) {
    const Mesh::Face& got = written.faces[f];
    const Mesh::Face meant = triangles ? Mesh::Face{expected[f][0], expected[f][1], expected[f][2], Mesh::kNone} : mesh.faces[f];
    const int corners = Mesh::isTriangle(meant) ? 3 : 4;
    if (Mesh::isTriangle(got) != Mesh::isTriangle(meant)) unlike(file, fmt::format("face {} has other corners", f));
    for (int k = 0; k < corners; ++k) {
      if (got[k] >= written.vertices.size() || (indexed && got[k] != meant[k]) ||
          !samePosition(written.vertices[got[k]], mesh.vertices[meant[k]]))
        unlike(file, fmt::format("{} {} differs from the mesh written", triangles ? "triangle" : "face", f));
    }
  }
  if (indexed)
    for (std::size_t v = 0; v < written.vertices.size(); ++v)
      if (!samePosition(written.vertices[v], mesh.vertices[v])) unlike(file, fmt::format("vertex {} differs from the mesh written", v));
}

MeshValidation writtenMeshValidation(const Mesh& written, const Mesh& mesh, const MeshValidation& inMemory) {
  MeshValidationOptions options;
  options.checkSelfIntersections = false;
  options.threads = 1;
  // As many vertices: `written` is `mesh` with its vertices moved (and, in an STL, renumbered);
  // fewer (STL merged some that float32 made equal): a mesh of its own.
  MeshValidation v = written.vertices.size() == mesh.vertices.size() ? validateMovedMesh(written, inMemory, options)
                                                                      : validateMesh(written, options);
  v.selfIntersectionsChecked = inMemory.selfIntersectionsChecked;
  v.selfIntersecting = inMemory.selfIntersecting;
  return v;
}

void checkWrittenStep(const fs::path& file) {
  const FileEnds ends = fileEnds(file, 13, 64);
  if (ends.head != "ISO-10303-21;") unlike(file, "it does not start as a STEP file (ISO-10303-21;)");
  std::string tail = ends.tail;
  while (!tail.empty() && std::isspace(static_cast<unsigned char>(tail.back()))) tail.pop_back();
  if (tail.size() < 17 || tail.compare(tail.size() - 17, 17, "END-ISO-10303-21;") != 0)
    unlike(file, fmt::format("{} bytes that do not end as a STEP file (END-ISO-10303-21;)", ends.size));
}

void checkWrittenIges(const fs::path& file) {
  constexpr std::size_t kRecord = 81;  // 80 columns and a newline
  const FileEnds ends = fileEnds(file, kRecord, kRecord);
  if (ends.size == 0 || ends.size % kRecord != 0 || ends.head.size() < 73 || ends.head[72] != 'S' || ends.tail[72] != 'T')
    unlike(file, fmt::format("{} bytes that are no whole IGES file (80-column records from S to T)", ends.size));
  // The terminate record counts the records of the start, global, directory and parameter sections.
  std::size_t records = 1;
  for (std::size_t field = 0; field < 4; ++field) {
    std::size_t count = 0;
    const char* start = ends.tail.data() + 8 * field + 1;
    while (*start == ' ') ++start;
    std::from_chars(start, ends.tail.data() + 8 * field + 8, count);
    records += count;
  }
  if (records * kRecord != ends.size)
    unlike(file, fmt::format("{} records, but its terminate record counts {}", ends.size / kRecord, records));
}

void checkWrittenText(const fs::path& file, std::string_view contents) {
  const std::string bytes = readAll(file);
  if (bytes != contents) unlike(file, fmt::format("{} bytes, expected {} bytes as written", bytes.size(), contents.size()));
}

}  // namespace bodymodel::detail
