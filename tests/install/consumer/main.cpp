// Uses the installed bodymodel: session -> curve set -> swept surface -> 15x6 grid mesh.
// Usage: app SESSION_FILE. Prints the library version and the mesh counts; exit status 1
// when the counts are not the 15x6 grid's (L·A = 90 faces, (L−1)·A + 2 = 86 vertices).
#include <cstdio>
#include <cstring>
#include <exception>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/sweep.hpp"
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
    const bodymodel::DigitizedSession session = bodymodel::readDigitizerFile(argv[1]);
    const bodymodel::CurveSet curves = bodymodel::buildCurveSet(session);
    const bodymodel::BodySurface body = bodymodel::sweepSurface(curves);
    const bodymodel::Mesh mesh = bodymodel::makeGridMesh(*body.surface, {15, 6});
    std::printf("bodymodel %s: %zu sections, %zu faces, %zu vertices\n", bodymodel::versionString(),
                curves.sections.size(), mesh.faces.size(), mesh.vertices.size());
    if (mesh.faces.size() != 90 || mesh.vertices.size() != 86) {
      std::fprintf(stderr, "expected 90 faces and 86 vertices\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
