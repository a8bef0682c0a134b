// Uses the installed bodymodel as a tracker would: bodymodel::build on a session, then the
// 15x6 tracking mesh of the model, and one more grid mesh from its surface.
// Usage: app SESSION_FILE. Prints the library version and the mesh counts; exit status 1
// when the counts are not the 15x6 grid's (L·A = 90 faces, (L−1)·A + 2 = 86 vertices).
#include <cstdio>
#include <cstring>
#include <exception>

#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/version.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: app SESSION_FILE\n");
    return 2;
  }
  // The headers and the library must come from the same install.
  if (std::strcmp(bodymodel::versionString(), BODYMODEL_VERSION_STRING) != 0) {
    std::fprintf(stderr, "library %s, headers %s\n", bodymodel::versionString(), BODYMODEL_VERSION_STRING);
    return 1;
  }
  try {
    const bodymodel::BodyModel model = bodymodel::build(bodymodel::recipeFromInputs({argv[1]}));
    const bodymodel::Mesh& mesh = model.low.mesh;
    const bodymodel::Mesh coarse = bodymodel::makeGridMesh(*model.surface.surface, {10, 4});
    std::printf("bodymodel %s: %zu sections, %zu faces, %zu vertices; 10x4: %zu faces\n", bodymodel::versionString(),
                model.curves.sections.size(), mesh.faces.size(), mesh.vertices.size(), coarse.faces.size());
    if (mesh.faces.size() != 90 || mesh.vertices.size() != 86 || coarse.faces.size() != 40) {
      std::fprintf(stderr, "expected 90 faces and 86 vertices, and 40 faces at 10x4\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
