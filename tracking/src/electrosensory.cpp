#include "bodymodel/tracking/electrosensory.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {
namespace {

using Vector3 = Eigen::Vector3d;

// The midline point at station x (linear between the model's section centroids).
Vector3 midlineAt(const TrackingModel& m, double x) {
  const auto& mid = m.midline;
  if (x <= mid.front().x()) return mid.front();
  for (std::size_t k = 1; k < mid.size(); ++k)
    if (x <= mid[k].x() && mid[k].x() > mid[k - 1].x()) {
      const double t = (x - mid[k - 1].x()) / (mid[k].x() - mid[k - 1].x());
      return mid[k - 1] + t * (mid[k] - mid[k - 1]);
    }
  return mid.back();
}

void bodyCoordinates(const TrackingModel& m, const Vector3& rest, SurfaceSample& s) {
  s.stationMm = rest.x();
  const Vector3 c = midlineAt(m, rest.x());
  double angle = std::atan2(rest.y() - c.y(), rest.z() - c.z()) * 180.0 / std::numbers::pi;
  if (angle < 0) angle += 360.0;
  s.angleDeg = angle >= 360.0 ? 0.0 : angle;
}

// Vector area (half the summed cross products), area and area centroid of a face.
struct FaceGeometry {
  Vector3 vectorArea = Vector3::Zero();
  double area = 0.0;
  Vector3 centroid = Vector3::Zero();
};

FaceGeometry faceGeometry(const Mesh::Face& f, const std::vector<Vector3>& v) {
  FaceGeometry g;
  const int corners = Mesh::isTriangle(f) ? 3 : 4;
  for (int k = 1; k + 1 < corners; ++k) {
    const Vector3 &a = v[f[0]], &b = v[f[k]], &c = v[f[k + 1]];
    const Vector3 cross = 0.5 * (b - a).cross(c - a);
    const double area = cross.norm();
    g.vectorArea += cross;
    g.area += area;
    g.centroid += area * (a + b + c) / 3.0;
  }
  if (g.area > 0) g.centroid /= g.area;
  return g;
}

}  // namespace

ElectrosensoryTables electrosensoryTables(const TrackingModel& m, const std::vector<Eigen::Vector3d>& posedIn) {
  const std::vector<Vector3>& posed = posedIn.empty() ? m.rest.vertices : posedIn;
  if (posed.size() != m.nodeCount())
    throw Error(ErrorKind::Internal, fmt::format("electrosensory tables: {} posed vertices for {} nodes", posed.size(), m.nodeCount()));
  ElectrosensoryTables t;
  t.faces.reserve(m.rest.faces.size());
  t.nodes.resize(m.nodeCount());
  std::vector<Vector3> nodeVectorArea(m.nodeCount(), Vector3::Zero());
  for (const auto& f : m.rest.faces) {
    const FaceGeometry g = faceGeometry(f, posed);
    const FaceGeometry rest = faceGeometry(f, m.rest.vertices);
    SurfaceSample s;
    s.position = g.centroid;
    s.normal = g.vectorArea.norm() > 0 ? Vector3(g.vectorArea.normalized()) : Vector3::Zero();
    s.areaMm2 = g.area;
    bodyCoordinates(m, rest.centroid, s);
    t.faces.push_back(s);
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 0; k < corners; ++k) {
      nodeVectorArea[f[k]] += g.vectorArea;
      t.nodes[f[k]].areaMm2 += g.area / corners;
    }
  }
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    SurfaceSample& s = t.nodes[i];
    s.position = posed[i];
    s.normal = nodeVectorArea[i].norm() > 0 ? Vector3(nodeVectorArea[i].normalized()) : Vector3::Zero();
    bodyCoordinates(m, m.rest.vertices[i], s);
  }
  return t;
}

std::string tableCsv(const std::vector<SurfaceSample>& rows) {
  std::string out = "index,x_mm,y_mm,z_mm,nx,ny,nz,area_mm2,station_x_mm,angle_deg\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SurfaceSample& s = rows[i];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", i, s.position.x(), s.position.y(), s.position.z(), s.normal.x(),
                       s.normal.y(), s.normal.z(), s.areaMm2, s.stationMm, s.angleDeg);
  }
  return out;
}

}  // namespace bodymodel::tracking
