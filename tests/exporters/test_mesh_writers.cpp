// Mesh writers: byte layout of each format, round trips through OpenMesh / assimp /
// our reader, deterministic bytes, and errors naming the path.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <regex>
#include <thread>
#include <zlib.h>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "modeler/mesh_shapes.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

struct DoubleTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
};
using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

class MeshWriters : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bodymodel_mesh_writers_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

MeshWriteOptions named(const std::string& specimen) {
  MeshWriteOptions o;
  o.specimen = specimen;
  return o;
}

// A mesh whose coordinates are not round numbers, with both triangles and quads.
Mesh testSphere() { return test::uvSphereMesh(12.345678, 5, 8); }

// Reads a file back through OpenMesh and checks vertex order, positions and face order.
void expectSameAsOpenMeshReads(const Mesh& mesh, const fs::path& path, double tolerance) {
  OpenMeshPoly om;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(om, path.string())) << path;
  ASSERT_EQ(om.n_vertices(), mesh.vertices.size());
  ASSERT_EQ(om.n_faces(), mesh.faces.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto p = om.point(OpenMeshPoly::VertexHandle(static_cast<int>(i)));
    EXPECT_NEAR(p[0], mesh.vertices[i].x(), tolerance);
    EXPECT_NEAR(p[1], mesh.vertices[i].y(), tolerance);
    EXPECT_NEAR(p[2], mesh.vertices[i].z(), tolerance);
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    std::vector<std::uint32_t> corners;
    for (auto v : om.fv_range(OpenMeshPoly::FaceHandle(static_cast<int>(f)))) corners.push_back(v.idx());
    const Mesh::Face& expected = mesh.faces[f];
    ASSERT_EQ(corners.size(), Mesh::isTriangle(expected) ? 3u : 4u) << "face " << f;
    // OpenMesh may start a face's loop at another corner; compare as a cyclic sequence.
    const auto start = std::find(corners.begin(), corners.end(), expected[0]) - corners.begin();
    for (std::size_t k = 0; k < corners.size(); ++k)
      EXPECT_EQ(corners[(start + k) % corners.size()], expected[k]) << "face " << f;
  }
}

TEST_F(MeshWriters, ObjKeepsQuadsOrderAndNamesTheSpecimen) {
  const Mesh cube = test::cubeMesh(10.0);
  std::ostringstream out;
  writeObj(cube, out, named("albifrons cast 3"));
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("# specimen: albifrons cast 3\n", 0), 0u) << text;
  EXPECT_NE(text.find("\nf 1 3 4 2\n"), std::string::npos) << text;  // first face, 1-based, as written
  std::size_t vLines = 0, fLines = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    vLines += line.rfind("v ", 0) == 0;
    fLines += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(vLines, 8u);
  EXPECT_EQ(fLines, 6u);

  const Mesh sphere = testSphere();
  writeObj(sphere, dir_ / "sphere.obj");
  expectSameAsOpenMeshReads(sphere, dir_ / "sphere.obj", 1e-5);  // float32 coordinates
}

TEST_F(MeshWriters, PlyBinaryLittleEndianByDefaultAndAsciiOnRequest) {
  const Mesh sphere = testSphere();
  writePly(sphere, dir_ / "sphere.ply", named("fish A"));
  const std::string bytes = readBytes(dir_ / "sphere.ply");
  const std::string header = bytes.substr(0, bytes.find("end_header"));
  EXPECT_NE(header.find("format binary_little_endian 1.0\ncomment specimen: fish A\n"), std::string::npos) << header;
  EXPECT_NE(header.find("element vertex " + std::to_string(sphere.vertices.size())), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(sphere.faces.size())), std::string::npos);
  expectSameAsOpenMeshReads(sphere, dir_ / "sphere.ply", 1e-5);

  MeshWriteOptions ascii = named("fish A");
  ascii.plyBinary = false;
  writePly(sphere, dir_ / "sphere_ascii.ply", ascii);
  EXPECT_NE(readBytes(dir_ / "sphere_ascii.ply").find("format ascii 1.0"), std::string::npos);
  expectSameAsOpenMeshReads(sphere, dir_ / "sphere_ascii.ply", 1e-5);
}

TEST_F(MeshWriters, OffKeepsQuadsAndOrder) {
  const Mesh cube = test::cubeMesh(10.0);
  std::ostringstream out;
  writeOff(cube, out);
  EXPECT_EQ(out.str().rfind("OFF\n8 6 0\n", 0), 0u) << out.str();
  const Mesh sphere = testSphere();
  writeOff(sphere, dir_ / "sphere.off");
  expectSameAsOpenMeshReads(sphere, dir_ / "sphere.off", 1e-5);
}

TEST_F(MeshWriters, BinaryStlLayoutHeaderAndNormals) {
  const Mesh cube = test::cubeMesh(10.0);
  std::ostringstream out;
  writeStl(cube, out, named("knifefish 190 mm"));
  const std::string bytes = out.str();
  ASSERT_EQ(bytes.size(), 84u + 12u * 50u);  // 6 quads → 12 triangles
  EXPECT_NE(bytes.rfind("solid", 0), 0u) << "a binary header starting with 'solid' confuses readers";
  EXPECT_NE(bytes.substr(0, 80).find("knifefish 190 mm"), std::string::npos);
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 12u);
  // First facet: triangle (0, 2, 3) of the bottom face z = 0; its normal is −z.
  float record[12];
  std::memcpy(record, bytes.data() + 84, sizeof record);
  EXPECT_FLOAT_EQ(record[0], 0.0f);
  EXPECT_FLOAT_EQ(record[1], 0.0f);
  EXPECT_FLOAT_EQ(record[2], -1.0f);
  EXPECT_FLOAT_EQ(record[6], 0.0f);   // vertex 2 = (0, 10, 0)
  EXPECT_FLOAT_EQ(record[7], 10.0f);
  EXPECT_FLOAT_EQ(record[9], 10.0f);  // vertex 3 = (10, 10, 0)
  EXPECT_FLOAT_EQ(record[10], 10.0f);
  // Second facet: the other half of that quad along the same diagonal, (0, 3, 1).
  std::memcpy(record, bytes.data() + 84 + 50, sizeof record);
  EXPECT_FLOAT_EQ(record[2], -1.0f);
  EXPECT_FLOAT_EQ(record[6], 10.0f);
  EXPECT_FLOAT_EQ(record[7], 10.0f);
  EXPECT_FLOAT_EQ(record[9], 10.0f);
  EXPECT_FLOAT_EQ(record[10], 0.0f);
}

TEST_F(MeshWriters, AsciiStlNamesTheSolid) {
  MeshWriteOptions options = named("fish B");
  options.stlBinary = false;
  std::ostringstream out;
  writeStl(test::octahedronMesh(5.0), out, options);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("solid fish B\n", 0), 0u);
  EXPECT_TRUE(text.ends_with("endsolid fish B\n"));
  std::size_t facets = 0;
  for (std::size_t at = text.find("facet normal"); at != std::string::npos; at = text.find("facet normal", at + 1))
    ++facets;
  EXPECT_EQ(facets, 8u);
  EXPECT_NE(text.find("facet normal 0.5773503 0.5773503 0.5773503"), std::string::npos) << text.substr(0, 200);
}

TEST_F(MeshWriters, StlReadsBackWithMergedVertices) {
  const Mesh sphere = testSphere();
  for (bool binary : {true, false}) {
    MeshWriteOptions options;
    options.stlBinary = binary;
    const fs::path path = dir_ / (binary ? "b.stl" : "a.stl");
    writeStl(sphere, path, options);
    const Mesh back = readMesh(path);
    EXPECT_EQ(back.vertices.size(), sphere.vertices.size()) << path;
    EXPECT_EQ(back.faces.size(), sphere.triangleCount()) << path;
  }
}

// Counts as assimp sees them after importing (no post-processing).
std::pair<std::size_t, std::size_t> assimpCounts(const fs::path& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  if (scene == nullptr) {
    ADD_FAILURE() << path << ": " << importer.GetErrorString();
    return {0, 0};
  }
  std::size_t vertices = 0, faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    vertices += scene->mMeshes[m]->mNumVertices;
    faces += scene->mMeshes[m]->mNumFaces;
  }
  return {vertices, faces};
}

TEST_F(MeshWriters, ThreeMfReimportsWithTheSameCountsAndIsReproducible) {
  const Mesh sphere = testSphere();
  write3mf(sphere, dir_ / "a.3mf", named("fish C"));
  const auto [vertices, faces] = assimpCounts(dir_ / "a.3mf");
  EXPECT_EQ(vertices, sphere.vertices.size());
  EXPECT_EQ(faces, sphere.triangleCount());
  const std::string first = readBytes(dir_ / "a.3mf");
  EXPECT_EQ(first.rfind("PK\x03\x04", 0), 0u) << "a 3MF file is a zip package";
  // Zip times have a 2 s resolution: write again after that and compare the bytes.
  std::this_thread::sleep_for(std::chrono::milliseconds(2100));
  write3mf(sphere, dir_ / "a.3mf", named("fish C"));
  EXPECT_TRUE(readBytes(dir_ / "a.3mf") == first) << "3MF bytes differ between runs";
  const Mesh back = readMesh(dir_ / "a.3mf");
  EXPECT_EQ(back.vertices.size(), sphere.vertices.size());
  EXPECT_EQ(back.faces.size(), sphere.triangleCount());
}

// A large mesh (over 20,000 triangles, and an entry over 1 MB) is formatted and checksummed on
// two threads unless told otherwise: the bytes must not depend on it.
TEST_F(MeshWriters, ThreeMfOfALargeMeshIsTheSameOnOneThreadAndOnTwo) {
  const Mesh large = test::uvSphereMesh(23.456789, 120, 100);
  ASSERT_GT(large.triangleCount(), 20000u);
  MeshWriteOptions one = named("large"), two = named("large");
  one.threads = 1;
  two.threads = 2;
  write3mf(large, dir_ / "one.3mf", one);
  write3mf(large, dir_ / "two.3mf", two);
  const std::string bytes = readBytes(dir_ / "one.3mf");
  EXPECT_GT(bytes.size(), 100000u);
  EXPECT_TRUE(bytes == readBytes(dir_ / "two.3mf")) << "3MF bytes differ between one and two threads";
  const Mesh back = readMesh(dir_ / "two.3mf");
  EXPECT_EQ(back.vertices.size(), large.vertices.size());
  EXPECT_EQ(back.faces.size(), large.triangleCount());
}

// The bytes of one entry of a zip archive (stored or deflated), found by its local header.
std::string zipEntry(const std::string& zip, const std::string& name) {
  const auto u16 = [&](std::size_t at) {
    return static_cast<unsigned>(static_cast<unsigned char>(zip[at])) |
           static_cast<unsigned>(static_cast<unsigned char>(zip[at + 1])) << 8;
  };
  const auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  for (std::size_t at = zip.find("PK\x03\x04"); at != std::string::npos; at = zip.find("PK\x03\x04", at + 4)) {
    const unsigned method = u16(at + 8), packed = u32(at + 18), size = u32(at + 22);
    const std::size_t nameLength = u16(at + 26), extraLength = u16(at + 28);
    if (zip.compare(at + 30, nameLength, name) != 0) continue;
    const std::string data = zip.substr(at + 30 + nameLength + extraLength, packed);
    if (method == 0) return data;
    std::string out(size, '\0');
    z_stream z{};
    inflateInit2(&z, -15);  // raw deflate, as zip stores it
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = static_cast<uInt>(data.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int status = inflate(&z, Z_FINISH);
    inflateEnd(&z);
    if (status != Z_STREAM_END) ADD_FAILURE() << name << ": inflate failed";
    return out;
  }
  ADD_FAILURE() << "no zip entry " << name;
  return {};
}

TEST_F(MeshWriters, ThreeMfCoordinatesKeepAtLeastNineSignificantDigits) {
  // Coordinates of a 190 mm body with digits down to 1e-9 mm; float32 would keep about 7.
  Mesh mesh;
  mesh.vertices = {{123.456789012, -98.7654321098, 0.0123456789012},
                   {187.123456789, 1.23456789012, -45.6789012345},
                   {-0.224003358938, 12.3456789012, 7.89012345678}};
  mesh.faces.push_back({0, 1, 2, Mesh::kNone});
  write3mf(mesh, dir_ / "digits.3mf", named("digits"));
  const std::string model = zipEntry(readBytes(dir_ / "digits.3mf"), "3D/3dmodel.model");
  static const std::regex vertex(R"re(<vertex x="([^"]+)" y="([^"]+)" z="([^"]+)"/>)re");
  std::vector<Eigen::Vector3d> back;
  for (auto it = std::sregex_iterator(model.begin(), model.end(), vertex); it != std::sregex_iterator(); ++it)
    back.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
  ASSERT_EQ(back.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double written = mesh.vertices[i][k];
      // Nine significant digits: within half a unit of the ninth digit.
      const double halfUnit = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(written))) - 8);
      EXPECT_LE(std::abs(back[i][k] - written), halfUnit) << "vertex " << i << " coordinate " << k << ": " << written;
    }
  }
}

TEST_F(MeshWriters, GltfIsValidJsonWithItsBinBufferAndReimports) {
  const Mesh sphere = testSphere();
  writeGltf(sphere, dir_ / "fish.gltf", named("fish D"));
  ASSERT_TRUE(fs::exists(dir_ / "fish.bin"));
  const auto json = nlohmann::json::parse(readBytes(dir_ / "fish.gltf"));
  EXPECT_EQ(json["asset"]["version"], "2.0");
  ASSERT_EQ(json["buffers"].size(), 1u);
  EXPECT_EQ(json["buffers"][0]["uri"], "fish.bin");
  EXPECT_EQ(json["buffers"][0]["byteLength"].get<std::size_t>(), fs::file_size(dir_ / "fish.bin"));
  const auto& primitive = json["meshes"][0]["primitives"][0];
  const auto& positions = json["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()];
  EXPECT_EQ(positions["count"].get<std::size_t>(), sphere.vertices.size());
  EXPECT_EQ(json["accessors"][primitive["indices"].get<std::size_t>()]["count"].get<std::size_t>(),
            3 * sphere.triangleCount());
  const auto [vertices, faces] = assimpCounts(dir_ / "fish.gltf");
  EXPECT_EQ(vertices, sphere.vertices.size());
  EXPECT_EQ(faces, sphere.triangleCount());
}

TEST_F(MeshWriters, GlbStreamAndFileAgreeAndReimport) {
  const Mesh sphere = testSphere();
  std::ostringstream out;
  writeGlb(sphere, out, named("fish E"));
  writeGlb(sphere, dir_ / "fish.glb", named("fish E"));
  const std::string bytes = readBytes(dir_ / "fish.glb");
  EXPECT_EQ(bytes.rfind("glTF", 0), 0u);
  EXPECT_TRUE(bytes == out.str());
  const auto [vertices, faces] = assimpCounts(dir_ / "fish.glb");
  EXPECT_EQ(vertices, sphere.vertices.size());
  EXPECT_EQ(faces, sphere.triangleCount());
}

TEST_F(MeshWriters, EveryFormatGivesTheSameBytesTwice) {
  const Mesh sphere = testSphere();
  for (const char* ext : {".obj", ".ply", ".off", ".stl", ".3mf", ".gltf", ".glb"}) {
    // Same file name in two folders: a .gltf names its .bin after itself.
    const std::string name = std::string("fish") + ext;
    fs::create_directories(dir_ / "one");
    fs::create_directories(dir_ / "two");
    writeMesh(sphere, dir_ / "one" / name, named("same"));
    writeMesh(sphere, dir_ / "two" / name, named("same"));
    EXPECT_TRUE(readBytes(dir_ / "one" / name) == readBytes(dir_ / "two" / name)) << ext;
  }
}

TEST_F(MeshWriters, WriteMeshDispatchesOnTheExtension) {
  const Mesh cube = test::cubeMesh(3.0);
  writeMesh(cube, dir_ / "CUBE.STL");
  EXPECT_EQ(fs::file_size(dir_ / "CUBE.STL"), 84u + 12u * 50u);
  writeMesh(cube, dir_ / "cube.off");
  EXPECT_EQ(readBytes(dir_ / "cube.off").rfind("OFF", 0), 0u);
  try {
    writeMesh(cube, dir_ / "cube.xyz");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("cube.xyz"), std::string::npos) << e.what();
  }
}

TEST_F(MeshWriters, AFailedWriteIsAnIoErrorNamingThePath) {
  const Mesh cube = test::cubeMesh(3.0);
  for (const char* name : {"cube.obj", "cube.ply", "cube.off", "cube.stl", "cube.3mf", "cube.gltf", "cube.glb"}) {
    const fs::path path = dir_ / "no such folder" / name;
    try {
      writeMesh(cube, path);
      ADD_FAILURE() << "expected an error for " << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Io) << name;
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
}

TEST_F(MeshWriters, BadMeshesAreGeometryErrors) {
  Mesh broken = test::cubeMesh(3.0);
  broken.faces[2][1] = 99;
  EXPECT_THROW(writeStl(broken, dir_ / "broken.stl"), Error);
  EXPECT_THROW(writeObj(broken, dir_ / "broken.obj"), Error);
  // Three triangles on one edge: STL can hold it, OpenMesh-backed formats refuse it.
  Mesh fin;
  fin.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.faces = {{0, 1, 2, Mesh::kNone}, {1, 0, 3, Mesh::kNone}, {0, 1, 4, Mesh::kNone}};
  EXPECT_NO_THROW(writeStl(fin, dir_ / "fin.stl"));
  try {
    writeObj(fin, dir_ / "fin.obj");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Geometry);
    EXPECT_NE(std::string(e.what()).find("face 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bodymodel
