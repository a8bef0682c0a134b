// Mesh reader: what is kept (quads, positions), what is merged (STL corners) and what is
// refused (clear errors naming the file).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/mesh_reader.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

const char* kCubeObj = R"(# unit cube of quads
v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f 1 5 7 3
f 2 4 8 6
)";

const char* kTetraStl = R"(solid tetra
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tetra
)";

Mesh readString(const std::string& bytes, const std::string& hint, const std::string& name = "test") {
  std::istringstream in(bytes);
  return readMesh(in, hint, name);
}

Error errorOf(const std::string& bytes, const std::string& hint, const std::string& name) {
  try {
    readString(bytes, hint, name);
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "non-bodymodel exception: " << e.what();
    return Error(ErrorKind::Internal, e.what());
  }
  ADD_FAILURE() << "no error";
  return Error(ErrorKind::Internal, "no error");
}

// The corner positions of a face, to compare faces independently of vertex numbering.
std::vector<Eigen::Vector3d> cornersOf(const Mesh& m, const Mesh::Face& f) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < (Mesh::isTriangle(f) ? 3 : 4); ++k) out.push_back(m.vertices[f[k]]);
  return out;
}

TEST(MeshReader, ObjQuadsStayQuadsInFileOrder) {
  const Mesh m = readString(kCubeObj, "obj");
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.faces.size(), 6u);
  for (const auto& f : m.faces) EXPECT_FALSE(Mesh::isTriangle(f));
  // Face 2 of the file is "f 1 2 6 5": (0,0,0) (1,0,0) (1,0,1) (0,0,1).
  const auto corners = cornersOf(m, m.faces[2]);
  EXPECT_EQ(corners[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(corners[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(corners[2], Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(corners[3], Eigen::Vector3d(0, 0, 1));
}

TEST(MeshReader, PolygonsWithMoreThanFourCornersBecomeFans) {
  const Mesh m = readString("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n", "obj");
  ASSERT_EQ(m.faces.size(), 3u);
  for (const auto& f : m.faces) {
    EXPECT_TRUE(Mesh::isTriangle(f));
    EXPECT_EQ(m.vertices[f[0]], Eigen::Vector3d(0, 0, 0));  // fan from the first corner
  }
}

TEST(MeshReader, StlCornersAreMerged) {
  const Mesh m = readString(kTetraStl, "stl");
  EXPECT_EQ(m.vertices.size(), 4u);  // 12 corners in the file, 4 positions
  EXPECT_EQ(m.faces.size(), 4u);
}

TEST(MeshReader, BinaryStlIsRead) {
  std::string bytes(80, ' ');
  const std::uint32_t count = 2;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& facet : facets) {
    bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
    bytes.append(2, '\0');
  }
  const Mesh m = readString(bytes, "stl");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.faces.size(), 2u);
}

TEST(MeshReader, OffAndPlyKeepQuads) {
  const Mesh off = readString("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "off");
  ASSERT_EQ(off.faces.size(), 1u);
  EXPECT_FALSE(Mesh::isTriangle(off.faces[0]));
  const Mesh ply = readString(
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
      "ply");
  ASSERT_EQ(ply.faces.size(), 1u);
  EXPECT_FALSE(Mesh::isTriangle(ply.faces[0]));
  EXPECT_EQ(ply.vertices.size(), 4u);
}

TEST(MeshReader, TheFormatIsGuessedWithoutAHint) {
  EXPECT_EQ(readString(kTetraStl, "").faces.size(), 4u);
  EXPECT_EQ(readString("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "").faces.size(), 1u);
}

TEST(MeshReader, FilesAreReadFromDisk) {
  const fs::path path = fs::temp_directory_path() / "bodymodel_mesh_reader_cube.obj";
  std::ofstream(path) << kCubeObj;
  const Mesh m = readMesh(path);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.faces.size(), 6u);
  fs::remove(path);
}

TEST(MeshReader, AMissingFileIsAnIoErrorNamingIt) {
  try {
    readMesh("/nonexistent/fish.stl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/fish.stl", 0), 0u) << e.what();
  }
}

TEST(MeshReader, AnEmptyFileIsAnInputErrorNamingIt) {
  const fs::path path = fs::temp_directory_path() / "bodymodel_mesh_reader_empty.stl";
  std::ofstream{path};
  try {
    readMesh(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(MeshReader, GarbageIsAnInputErrorNamingTheSource) {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage.push_back(static_cast<char>((i * 7919 + 13) % 251));
  const Error e = errorOf(garbage, "", "junk.bin");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("junk.bin", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
}

// A binary STL with `promised` in its header and `bytes` bytes after the header.
std::string binaryStl(std::uint32_t promised, std::size_t bytes) {
  std::string stl = "binary STL, units mm";
  stl.resize(80, ' ');
  stl.append(reinterpret_cast<const char*>(&promised), 4);
  stl.append(bytes, '\0');
  return stl;
}

TEST(MeshReader, ATruncatedBinaryStlSaysWhatItsHeaderPromisesAndWhatItHolds) {
  Error e = errorOf(binaryStl(1000, 3 * 50 + 20), "stl", "cut.stl");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_STREQ(e.what(),
               "cut.stl: a binary STL whose header promises 1000 triangles (50084 bytes) holds 3 whole triangles "
               "and 20 bytes of another (254 bytes); the file is truncated: copy or export it again");
  e = errorOf(binaryStl(2, 2 * 50 + 7), "stl", "long.stl");
  EXPECT_STREQ(e.what(),
               "long.stl: a binary STL whose header promises 2 triangles (184 bytes) holds 2 whole triangles and 7 "
               "bytes of another (191 bytes); the file has bytes after its last triangle: export it again");
  e = errorOf(binaryStl(0, 0).substr(0, 40), "stl", "stub.stl");
  EXPECT_STREQ(e.what(),
               "stub.stl: a binary STL of 40 bytes ends inside its 84-byte header; expected a complete STL file (the "
               "file is truncated)");
}

TEST(MeshReader, ATruncatedBinaryStlOnDiskIsCheckedToo) {
  const fs::path path = fs::temp_directory_path() / "bodymodel_mesh_reader_cut.STL";
  std::ofstream(path, std::ios::binary) << binaryStl(12, 5 * 50);
  try {
    readMesh(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()), path.string() + ": a binary STL whose header promises 12 triangles (684 bytes) "
                                                      "holds 5 whole triangles (334 bytes); the file is truncated: "
                                                      "copy or export it again");
  }
  fs::remove(path);
}

TEST(MeshReader, TruncatedBinaryStlIsAnInputError) {
  std::string bytes(80, ' ');
  const std::uint32_t count = 1000;  // promises 50 kB, delivers none
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  bytes.append(100, '\0');
  const Error e = errorOf(bytes, "stl", "short.stl");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("short.stl", 0), 0u) << e.what();
}

// Regression (fuzzing): assimp 5.2 read past the end of these binary PLY files.
TEST(MeshReader, BrokenBinaryPlyIsRefusedBeforeAssimpSeesIt) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body(36, '\0');
  body += '\x03';
  body.append(12, '\0');
  EXPECT_EQ(readString(header + body, "ply").faces.size(), 1u);  // the complete file is fine

  Error e = errorOf(header + body.substr(0, 40), "ply", "short.ply");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("short.ply: ", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("ends inside element 'face' 0"), std::string::npos) << e.what();

  e = errorOf("ply\nformat binary_little_endian 1.0\nelement vertex 8rop\nproperty float y\n", "ply", "nohead.ply");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(e.where().file, "nohead.ply");
  EXPECT_EQ(e.where().line, 3u) << e.what();  // "element vertex 8rop" is not NAME COUNT

  e = errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n0\n", "ply", "type.ply");
  EXPECT_EQ(e.where().line, 4u) << e.what();
  EXPECT_NE(std::string(e.what()).find("unknown PLY property type 'quad'"), std::string::npos) << e.what();
}

TEST(MeshReader, AFileWithoutFacesIsAnInputError) {
  const Error e = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n", "obj", "points.obj");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("points.obj", 0), 0u) << e.what();
}

TEST(MeshReader, OutOfRangeIndicesAreRefused) {
  // (assimp's OFF reader clamps such indices silently; its OBJ reader refuses them.)
  const Error e = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "obj", "bad.obj");
  EXPECT_EQ(e.kind(), ErrorKind::Input);
  EXPECT_EQ(std::string(e.what()).rfind("bad.obj: ", 0), 0u) << e.what();
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace bodymodel

TEST(MeshReaderDamagedArchive, AssimpAbortingOnADamaged3mfBecomesOneClearError) {
  // assimp 5.2 aborts the process on this archive (found by fuzzing); the reader imports
  // zip-based files in a child process and reports the death as an input error.
  const std::filesystem::path file =
      std::filesystem::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/mesh_reader/crash_3mf_zip_assertion.3mf";
  try {
    bodymodel::readMesh(file);
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": the file is damaged: assimp's mesh reader crashed", 0), 0u)
        << e.what();
  }
}

// An archive with an entry that fails its CRC-32 check and one byte in front of it:
// assimp's zip library still finds the archive, so the reader must not go by the first bytes.
TEST(MeshReaderDamagedArchive, AnArchiveBehindAPrefixIsStillReadInAChild) {
  const std::filesystem::path file =
      std::filesystem::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/mesh_reader/crash_3mf_prefixed_bad_crc.3mf";
  const std::string expected = ": the file is damaged: assimp's mesh reader crashed on it (abort)";
  try {
    bodymodel::readMesh(file);
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + expected, 0), 0u) << e.what();
  }
  std::ifstream bytes(file, std::ios::binary);
  try {
    bodymodel::readMesh(bytes, "", "prefixed.3mf");
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind("prefixed.3mf" + expected, 0), 0u) << e.what();
  }
}

// The input this crash was first reported with, when the checkout has it (skipped otherwise).
TEST(MeshReaderDamagedArchive, TheReportedPrefixedZipAbortIsOneClearError) {
  const std::filesystem::path file = std::filesystem::path(BODYMODEL_SHARED_DIR) / "regressions/prefixed-zip-abort.3mf";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  try {
    bodymodel::readMesh(file);
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": the file is damaged: assimp's mesh reader crashed", 0), 0u)
        << e.what();
  }
}
