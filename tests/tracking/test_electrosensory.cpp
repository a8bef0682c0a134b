// Electrosensory tables: areas, outward normals, body coordinates, and posed tables.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "bodymodel/tracking/electrosensory.hpp"
#include "tracking/sample_model.hpp"

namespace bodymodel::tracking {
namespace {

using sample::highModel;
using sample::lowModel;
using Vector3 = Eigen::Vector3d;

// The mesh's area as the sum of its triangles (quads split 0-1-2, 0-2-3).
double meshArea(const Mesh& m) {
  double a = 0;
  for (const auto& f : m.faces) {
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 1; k + 1 < corners; ++k)
      a += 0.5 * (m.vertices[f[k]] - m.vertices[f[0]]).cross(m.vertices[f[k + 1]] - m.vertices[f[0]]).norm();
  }
  return a;
}

void checkTables(const TrackingModel& m, const std::vector<Vector3>& posed) {
  const ElectrosensoryTables t = electrosensoryTables(m, posed);
  Mesh mesh{posed.empty() ? m.rest.vertices : posed, m.rest.faces};
  ASSERT_EQ(t.faces.size(), mesh.faces.size());
  ASSERT_EQ(t.nodes.size(), mesh.vertices.size());
  double faceArea = 0, nodeArea = 0, fluxVolume = 0;
  for (const auto& f : t.faces) {
    faceArea += f.areaMm2;
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    fluxVolume += f.position.dot(f.normal) * f.areaMm2 / 3.0;  // divergence theorem: ∮ x·n dA / 3
  }
  for (const auto& n : t.nodes) {
    nodeArea += n.areaMm2;
    EXPECT_NEAR(n.normal.norm(), 1.0, 1e-12);
  }
  const double area = meshArea(mesh);
  EXPECT_NEAR(faceArea / area, 1.0, 1e-9);
  EXPECT_NEAR(nodeArea / area, 1.0, 1e-9);
  // Outward: the flux volume is the (positive) signed volume of the mesh.
  const double volume = signedVolume(mesh);
  EXPECT_GT(volume, 0);
  EXPECT_NEAR(fluxVolume / volume, 1.0, 2e-3);
  // Each face's row is that face's geometry; each node's normal leans outward from the midline.
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const auto& f = mesh.faces[i];
    const Vector3 e1 = mesh.vertices[f[1]] - mesh.vertices[f[0]], e2 = mesh.vertices[f[2]] - mesh.vertices[f[0]];
    if (Mesh::isTriangle(f)) {
      EXPECT_LT((t.faces[i].position - (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3).norm(), 1e-9);
      EXPECT_LT((t.faces[i].normal - e1.cross(e2).normalized()).norm(), 1e-9);
    }
  }
}

TEST(Electrosensory, RestTablesOfTheHighAndLowMeshes) {
  checkTables(highModel(), {});
  checkTables(lowModel(), {});
}

TEST(Electrosensory, APosedTableMatchesThePosedGeometryAndKeepsTheBodyCoordinates) {
  const TrackingModel& m = highModel();
  Dof d;
  d.x = 30;
  d.yawDeg = 40;
  d.rollDeg = -15;
  d.lateralMm = 35;
  d.dvMm = -10;
  const auto posed = poseVertices(m, d);
  checkTables(m, posed);
  const ElectrosensoryTables rest = electrosensoryTables(m), bent = electrosensoryTables(m, posed);
  for (std::size_t i = 0; i < rest.faces.size(); ++i) {
    EXPECT_EQ(bent.faces[i].stationMm, rest.faces[i].stationMm);
    EXPECT_EQ(bent.faces[i].angleDeg, rest.faces[i].angleDeg);
  }
  // The rigid anterior body's faces only moved rigidly: their areas are unchanged.
  for (std::size_t i = 0; i < 22 * 10; ++i) EXPECT_NEAR(bent.faces[i].areaMm2, rest.faces[i].areaMm2, 1e-9);
}

TEST(Electrosensory, AnglesGoFromDorsalTowardTheRight) {
  const TrackingModel& m = lowModel();
  const ElectrosensoryTables t = electrosensoryTables(m);
  // Ring 7's nodes: the first is dorsal (about 0°), the next ones toward the right (+y), increasing.
  const std::size_t first = 1 + 6 * 6;
  EXPECT_LT(std::min(t.nodes[first].angleDeg, 360 - t.nodes[first].angleDeg), 10.0);
  for (std::size_t i = first + 1; i < first + 6; ++i) EXPECT_GT(t.nodes[i].angleDeg, t.nodes[i - 1].angleDeg);
  EXPECT_NEAR(t.nodes[first + 3].angleDeg, 180.0, 15.0);  // ventral
  EXPECT_GT(m.rest.vertices[first + 1].y(), 0);
}

TEST(Electrosensory, CsvHasAHeaderAndOneRowPerSample) {
  const ElectrosensoryTables t = electrosensoryTables(lowModel());
  const std::string csv = tableCsv(t.faces);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "index,x_mm,y_mm,z_mm,nx,ny,nz,area_mm2,station_x_mm,angle_deg");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 9);
    ++rows;
  }
  EXPECT_EQ(rows, 90u);
}

}  // namespace
}  // namespace bodymodel::tracking
