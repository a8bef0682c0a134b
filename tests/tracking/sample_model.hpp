#pragma once
// The shipped sample built once per test program, and its tracking models.
#include <filesystem>

#include "bodymodel/pipeline.hpp"
#include "bodymodel/tracking/model_from_build.hpp"

namespace bodymodel::tracking::sample {

inline const BodyModel& sampleBody() {
  static const BodyModel model =
      build(recipeFromInputs({std::filesystem::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml"}));
  return model;
}
inline const TrackingModel& lowModel() {
  static const TrackingModel m = makeTrackingModel(sampleBody(), sampleBody().low);
  return m;
}
inline const TrackingModel& highModel() {
  static const TrackingModel m = makeTrackingModel(sampleBody(), sampleBody().high);
  return m;
}

}  // namespace bodymodel::tracking::sample
