// 3MF and glTF 2.0 writers through assimp's Exporter: the Mesh becomes a one-mesh,
// one-node, one-material aiScene of triangles (quads split along the a–c diagonal).
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/text_file.hpp"
#include "mesh_writers_common.hpp"

namespace bodymodel {
namespace {

std::unique_ptr<aiScene> toAssimpScene(const Mesh& mesh, const MeshWriteOptions& options) {
  detail::checkMeshIndices(mesh);
  const std::string name = detail::specimenLabel(options);
  auto scene = std::make_unique<aiScene>();  // owns everything below (aiScene's destructor frees it)

  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  const aiString materialName("body");
  scene->mMaterials[0]->AddProperty(&materialName, AI_MATKEY_NAME);

  auto* out = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1];
  scene->mMeshes[0] = out;
  out->mName = aiString(name);
  out->mMaterialIndex = 0;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[mesh.vertices.size()];
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    out->mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()), static_cast<ai_real>(p.z()));
  }
  const auto triangles = detail::splitIntoTriangles(mesh);
  out->mNumFaces = static_cast<unsigned>(triangles.size());
  out->mFaces = new aiFace[triangles.size()];
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    aiFace& face = out->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{triangles[f][0], triangles[f][1], triangles[f][2]};
  }

  // The mesh hangs from a child of the root: assimp's 3MF exporter only writes the
  // meshes of the root's children.
  scene->mRootNode = new aiNode(name);
  auto* body = new aiNode(name);
  body->mParent = scene->mRootNode;
  body->mNumMeshes = 1;
  body->mMeshes = new unsigned[1]{0};
  scene->mRootNode->addChildren(1, &body);
  return scene;
}

void exportToFile(const Mesh& mesh, const std::filesystem::path& path, const char* formatId,
                  const MeshWriteOptions& options) {
  const auto scene = toAssimpScene(mesh, options);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), formatId, path.string()) != aiReturn_SUCCESS)
    throwIoError(path.string(), std::string("assimp could not write the file: ") + exporter.GetErrorString());
  if (!std::filesystem::exists(path)) throwIoError(path.string(), "assimp reported success but wrote no file");
}

// A zip package stores a modification time and date per entry; assimp's zip writer puts
// the current time there. Overwrite them (local headers and central directory) with a
// fixed date, 1980-01-01 00:00, the zip epoch, so the package bytes are reproducible.
void fixZipTimestamps(const std::filesystem::path& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwIoError(path.string(), "cannot reopen the written 3MF package");
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto readU16 = [&](std::size_t at) {
    return static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 8;
  };
  auto readU32 = [&](std::size_t at) { return readU16(at) | readU16(at + 2) << 16; };
  auto setDosTime = [&](std::size_t at) {  // time (2 bytes) then date (2 bytes)
    const unsigned char fixed[4] = {0x00, 0x00, 0x21, 0x00};  // 00:00:00, 1980-01-01
    std::memcpy(&bytes[at], fixed, 4);
  };
  // The central directory is found through the end-of-central-directory record.
  const std::size_t eocd = bytes.rfind(std::string("PK\x05\x06", 4));
  if (eocd == std::string::npos || eocd + 22 > bytes.size())
    throw Error(ErrorKind::Internal, "assimp wrote a 3MF package without a zip directory: " + path.string());
  const unsigned entries = readU16(eocd + 10);
  std::size_t at = readU32(eocd + 16);
  for (unsigned e = 0; e < entries; ++e) {
    if (at + 46 > bytes.size() || readU32(at) != 0x02014b50u)
      throw Error(ErrorKind::Internal, "unexpected zip directory in the 3MF package: " + path.string());
    setDosTime(at + 12);
    const std::size_t local = readU32(at + 42);
    if (local + 30 > bytes.size() || readU32(local) != 0x04034b50u)
      throw Error(ErrorKind::Internal, "unexpected zip entry in the 3MF package: " + path.string());
    setDosTime(local + 10);
    at += 46 + readU16(at + 28) + readU16(at + 30) + readU16(at + 32);
  }
  writeTextFile(path, bytes);
}

}  // namespace

void write3mf(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  exportToFile(mesh, path, "3mf", options);
  fixZipTimestamps(path);
}

void writeGltf(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  exportToFile(mesh, path, "gltf2", options);
}

void writeGlb(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  const auto scene = toAssimpScene(mesh, options);
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "glb2");
  if (blob == nullptr) throw Error(ErrorKind::Io, std::string("assimp could not write GLB: ") + exporter.GetErrorString());
  out.write(static_cast<const char*>(blob->data), static_cast<std::streamsize>(blob->size));
  if (!out) throw Error(ErrorKind::Io, "writing the GLB stream failed");
}

void writeGlb(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { writeGlb(mesh, out, options); });
}

}  // namespace bodymodel
