#pragma once
// Renders a synthetic reference photo: a dark fish silhouette lying on a 1 cm grid (thin dark
// lines on a light background), seen through a mild perspective (a homography), with blur,
// uneven light and sensor noise. Deterministic for a seed. The exact mapping from body-frame
// millimetres to pixels is returned, so a correction stage can be tested against it.
//
// Frames: body (x, z) mm (the lateral silhouette, x toward the tail, z dorsal) → grid-plane mm
// (a rigid 2-D placement of the fish on the grid: small seeded tilt and shift; grid lines at
// multiples of gridMm, origin at the grid's lower-left corner, z up) → pixels (x right, y down,
// pixel centres at integer coordinates as in OpenCV) by a homography.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace bodymodel {

struct PhotoRenderOptions {
  std::uint64_t seed = 1;          // drives placement, perspective, light direction and noise
  double pxPerMm = 10.0;           // nominal scale before the perspective
  double gridMm = 10.0;            // grid spacing
  double gridLineMm = 0.3;         // grid line width
  double gridWidthMm = 220.0;      // grid area along the body
  double gridHeightMm = 60.0;      // grid area across it
  double marginPx = 30.0;          // paper margin around the grid area
  double perspective = 0.01;       // corner displacement, as a fraction of the image size (0: none)
  double maxTiltDeg = 2.0;         // the fish lies rotated by a seeded angle in ±maxTiltDeg
  double maxShiftMm = 4.0;         // ... and shifted from the grid centre by up to this much
  double blurSigmaPx = 1.2;        // optical blur (Gaussian)
  double lightFalloff = 0.18;      // brightness drops by up to this fraction (gradient + vignette)
  double noiseSigma = 2.0;         // grey levels of Gaussian sensor noise
  int paperLevel = 228;            // reflectance grey levels: paper,
  int gridLevel = 140;             // grid lines (lighter than the paper/fish mid-level),
  int fishLevel = 35;              // fish
  int supersample = 4;             // anti-aliasing: render at this factor, then area-average
};

struct LateralPhoto {
  int width = 0, height = 0;
  std::vector<std::uint8_t> gray;  // row-major, width × height, 8-bit grey
  Eigen::Matrix3d bodyToGrid = Eigen::Matrix3d::Identity();   // homogeneous 2-D, body (x, z) mm → grid mm
  Eigen::Matrix3d gridToPixel = Eigen::Matrix3d::Identity();  // homography, grid mm → pixel
  Eigen::Matrix3d bodyToPixel = Eigen::Matrix3d::Identity();  // gridToPixel · bodyToGrid
};

// `outline`: the closed silhouette polygon in body (x, z) mm (at least 3 points; the fish's
// centre, the middle of its bounding box, is placed at the grid centre before tilt and shift).
LateralPhoto renderLateralPhoto(const std::vector<Eigen::Vector2d>& outline, const PhotoRenderOptions& options = {});

// PNG, 8-bit grey; throws an Io error naming the path when it cannot be written.
void writePng(const LateralPhoto& photo, const std::filesystem::path& path);

// Applies a homogeneous 2-D transform to a point.
Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p);

}  // namespace bodymodel
