#pragma once
// Electrosensory tables, the input of boundary-element codes: per face and per node of a
// grid mesh (at rest or posed), the position, unit outward normal and area, with the body
// coordinates of the point (station x and the angle around the midline) taken at rest, so
// that a posed table row describes the same patch of skin as the rest table's row.
#include <string>
#include <vector>

#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::tracking {

struct SurfaceSample {
  Eigen::Vector3d position;  // face: area centroid; node: the node (mm, as posed)
  Eigen::Vector3d normal;    // unit, outward; a node's is the area-weighted mean of its faces'
  double areaMm2 = 0.0;      // face: its area; node: a 1/3 (triangle) or 1/4 (quad) share of each face around it
  double stationMm = 0.0;    // body coordinates at rest: x of the point in the body frame,
  double angleDeg = 0.0;     // and the angle around the midline there: 0 dorsal, 90 the fish's right, in [0, 360)
};

struct ElectrosensoryTables {
  std::vector<SurfaceSample> faces;  // in the mesh's face order
  std::vector<SurfaceSample> nodes;  // in the mesh's node order
};

// Tables of the model's mesh with the vertices `posed` (the rest vertices when empty). A quad
// counts as the two triangles (0, 1, 2) and (0, 2, 3), as every mesh writer splits it.
ElectrosensoryTables electrosensoryTables(const TrackingModel& model, const std::vector<Eigen::Vector3d>& posed = {});

// CSV with a header line: index,x_mm,y_mm,z_mm,nx,ny,nz,area_mm2,station_x_mm,angle_deg
// (numbers in their shortest exact form).
std::string tableCsv(const std::vector<SurfaceSample>& rows);

}  // namespace bodymodel::tracking
