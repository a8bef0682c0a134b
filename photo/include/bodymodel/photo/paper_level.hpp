#pragma once
// The photo with the paper's uneven light divided out. The grid calibration and the silhouette
// both start from it; a caller that runs both computes it once (levelToPaper) and passes it to
// each, rather than have each compute it again from the photo.
#include <vector>

#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo {

struct LevelledPhoto {
  int width = 0, height = 0;
  std::vector<float> grey;  // row-major: the photo's grey over the paper's level there (paper ≈ 1)
};

// The paper's level is the bright end (90th percentile) of 32 × 32 pixel blocks; blocks well
// below a smooth fit through them (the fish) take the fit's value instead; the level is then
// smoothed and interpolated to every pixel.
LevelledPhoto levelToPaper(const Image& photo);

}  // namespace bodymodel::photo
