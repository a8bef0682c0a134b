// Independent check of the binary STL writer: ADMesh (a separate STL validator) must find a
// written closed sphere to be one part with no degenerate or disconnected facets.
// Skipped when admesh is not installed (it is in scripts/debian-packages.txt).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <regex>
#include <string>

#include "bodymodel/exporters/mesh_writers.hpp"
#include "modeler/mesh_shapes.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

// The first number after `label` in ADMesh's report (the "Original" column).
double field(const std::string& report, const std::string& label) {
  const std::regex pattern(label + R"(\s*:\s*(-?[0-9.]+))");
  std::smatch match;
  if (!std::regex_search(report, match, pattern)) {
    ADD_FAILURE() << "ADMesh report has no '" << label << "':\n" << report;
    return -1;
  }
  return std::stod(match[1].str());
}

TEST(StlAdmesh, ClosedSphereIsOnePartWithoutBadFacets) {
  if (std::system("command -v admesh >/dev/null 2>&1") != 0) GTEST_SKIP() << "admesh is not installed";
  const fs::path path = fs::temp_directory_path() / "bodymodel_admesh_sphere.stl";
  const Mesh sphere = test::uvSphereMesh(20.0, 31, 64);
  writeStl(sphere, path, {"admesh check", true});
  const std::string report = capture("admesh '" + path.string() + "' 2>&1");
  fs::remove(path);
  EXPECT_NE(report.find("Binary STL file"), std::string::npos) << report;
  EXPECT_EQ(field(report, "Number of facets"), static_cast<double>(sphere.triangleCount()));
  EXPECT_EQ(field(report, "Number of parts"), 1.0);
  EXPECT_EQ(field(report, "Degenerate facets"), 0.0);
  EXPECT_EQ(field(report, "Total disconnected facets"), 0.0);
  EXPECT_EQ(field(report, "Facets reversed"), 0.0);   // consistent orientation
  EXPECT_EQ(field(report, "Backwards edges"), 0.0);
  // ADMesh's volume (float32) agrees with the sphere's within the tessellation error.
  EXPECT_NEAR(field(report, "Volume") / (4.0 / 3.0 * std::numbers::pi * 8000.0), 1.0, 1e-2);
}

}  // namespace
}  // namespace bodymodel
