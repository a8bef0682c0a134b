// glTF 2.0 writers through assimp's Exporter: the Mesh becomes a one-mesh,
// one-node, one-material aiScene of triangles (quads split along the a–c diagonal).
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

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
    throwIoError(path.string(),
                 std::string("assimp could not write the file: ") + exporter.GetErrorString() + writeFailureReason(path));
  if (!std::filesystem::exists(path)) throwIoError(path.string(), "assimp reported success but wrote no file" + writeFailureReason(path));
}

}  // namespace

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
