#pragma once
// The tracking model of a build's grid mesh, with the surface's section centroids as its
// midline and the recipe's rigid fraction.
#include "bodymodel/body_model.hpp"
#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::tracking {

// `grid` is model.low or model.high (or any grid mesh made with makeGridMesh on
// model.surface.surface).
TrackingModel makeTrackingModel(const BodyModel& model, const GridMeshResult& grid);

}  // namespace bodymodel::tracking
