#pragma once
// truth.json of a simulated session: the species parameters, seed and options, the pose
// (body → digitizer), the stations, the noise definition, the units, every curve's place in
// session.txt, and (when a photo was rendered) its exact body-mm → pixel mapping (homography
// and lens distortion) and its outline in pixels.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "bodymodel/simulate/lens_distortion.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"

namespace bodymodel {

// The reference photo's geometry, as returned by the renderer (photo_render.hpp).
struct PhotoTruth {
  std::string file = "photo-lateral.png";
  int width = 0, height = 0;                                  // pixels
  double pxPerMm = 10.0;                                      // nominal, before the perspective
  double gridMm = 10.0;
  Eigen::Matrix3d bodyToGrid = Eigen::Matrix3d::Identity();   // body (x, z) mm → grid mm
  Eigen::Matrix3d gridToPixel = Eigen::Matrix3d::Identity();  // grid mm → pixel (homography)
  Eigen::Matrix3d bodyToPixel = Eigen::Matrix3d::Identity();  // body (x, z) mm → ideal pixel
  RadialDistortion lens;                                      // ideal pixel → image pixel
  std::vector<Eigen::Vector2d> outlinePx;                     // the silhouette in image pixels (as seen: with the parallax)
  int channels = 1, bitDepth = 8;
  PhotoView view = PhotoView::Lateral;                        // lateral (x–z) or dorsal (x–y, file photo-dorsal.png)
  double cameraHeightMm = 0.0, liftMm = 0.0;                  // the parallax rendered (0: none; no "parallax" block)
  Eigen::Vector2d nadirGridMm = Eigen::Vector2d::Zero();      // the camera's nadir on the grid
};

struct TruthFiles {
  std::string session = "session.txt";
  std::string mesh = "truth.obj";
  int meshLongitudinal = 200;  // the truth mesh grid, L × A
  int meshAround = 48;
};

// Deterministic JSON text (2-space indent, keys in a fixed order, trailing newline). The lateral
// photo's block is "photo", the top photo's (when rendered) "photo_dorsal", with the same fields.
std::string simulationTruthJson(const SimulatedCast& cast, const TruthFiles& files,
                                const std::optional<PhotoTruth>& photo,
                                const std::optional<PhotoTruth>& dorsalPhoto = std::nullopt);

}  // namespace bodymodel
