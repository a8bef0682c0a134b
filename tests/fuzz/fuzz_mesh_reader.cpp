// Fuzz target of the mesh reader's stream entry point: any bytes must give a Mesh or one
// bodymodel::Error, never a crash. The format is guessed from the content (no hint), as
// for a file with an unknown extension; the first byte may also pick a hint, so that each
// importer's own parser is reached even when its signature check would refuse the bytes.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kHints[] = {"obj", "ply", "off", "stl", "glb", "3mf"};
  std::string hint;
  std::size_t skip = 0;
  // A leading '#N' (N a digit 0–5) selects a hint; everything else is auto-detected.
  if (size >= 2 && data[0] == '#' && data[1] >= '0' && data[1] <= '5') {
    hint = kHints[data[1] - '0'];
    skip = 2;
  }
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + skip, size - skip));
  try {
    const bodymodel::Mesh mesh = bodymodel::readMesh(in, hint, "fuzz");
    // The reader promises indices in range.
    for (const auto& face : mesh.faces)
      for (int k = 0; k < (bodymodel::Mesh::isTriangle(face) ? 3 : 4); ++k)
        if (face[k] >= mesh.vertices.size()) __builtin_trap();
  } catch (const bodymodel::Error&) {
    // expected for bad input
  }
  return 0;
}
