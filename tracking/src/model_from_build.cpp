#include "bodymodel/tracking/model_from_build.hpp"

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {

TrackingModel makeTrackingModel(const BodyModel& model, const GridMeshResult& grid) {
  if (!model.surface.surface) throw Error(ErrorKind::Internal, "tracking model: the body model has no surface");
  std::vector<Eigen::Vector3d> midline;
  for (double v : gridStationParameters(*model.surface.surface, grid.grid)) midline.push_back(sectionCentroid(*model.surface.surface, v));
  // The poles are the mesh's own pole nodes, so that the tail tip is exactly the midline's end.
  midline.front() = grid.mesh.vertices.front();
  midline.back() = grid.mesh.vertices.back();
  return makeTrackingModel(grid.mesh, grid.grid, model.recipe.tracking.rigidFraction, std::move(midline));
}

}  // namespace bodymodel::tracking
