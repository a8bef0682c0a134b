#pragma once
// Renders a synthetic reference photo of the undistorted fish lying on its side, just under
// water, over a printed line grid, as a camera would take it:
//  - the paper and its grid lines (every gridMm, visible all around the fish), a slight
//    shadow of the fish on the paper, and the fish's thin edge letting the grid show through;
//  - the fish shaded and textured: a darker back and a lighter belly, darker toward its rims
//    (the body turns away), mottling, pale patches, an eye with its catch-light, highlights;
//  - the camera: a mild perspective (a homography), one radial lens-distortion term, uneven
//    light (a gradient and a vignette), optical blur, sensor noise (read noise and shot
//    noise), 8 or 16 bits, grey or colour; written as PNG, or as JPEG at a chosen quality.
// Deterministic for a seed. The exact mapping from body-frame millimetres to pixels and the
// outline in pixels are returned, so that calibration and segmentation can be tested.
//
// Two views: lateral (the fish on its side, its x–z silhouette) and dorsal (seen from above,
// its x–y silhouette: the width profile). Parallax (cameraHeightMm > 0): the outline lies
// above the grid (OutlineHeight: on the side view the body's largest half-width, plus liftMm) and
// a camera at that height above the grid sees it magnified about its nadir (the grid point
// under the image centre): seen = c + (g − c)·D/(D − d). Without it (the default) the
// outline lies in the grid plane.
//
// Frames: body (x, z) mm (the lateral silhouette, x toward the tail, z dorsal) → grid-plane mm
// (a rigid 2-D placement of the fish on the grid: small seeded tilt and shift; grid lines at
// multiples of gridMm, origin at the grid's lower-left corner, z up) → ideal pixels by a
// homography → image pixels by the lens distortion (x right, y down, pixel centres at integer
// coordinates as in OpenCV).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "bodymodel/simulate/lens_distortion.hpp"
#include "bodymodel/simulate/parametric_body.hpp"

namespace bodymodel {

struct PhotoRenderOptions {
  std::uint64_t seed = 1;          // drives placement, perspective, light, fish pattern and noise
  double pxPerMm = 10.0;           // nominal scale before the perspective
  double gridMm = 10.0;            // grid spacing
  double gridLineMm = 0.3;         // grid line width
  double gridWidthMm = 220.0;      // grid area along the body
  double gridHeightMm = 60.0;      // grid area across it
  double marginPx = 30.0;          // paper margin around the grid area
  double perspective = 0.01;       // corner displacement, as a fraction of the image size (0: none)
  double radialK1 = -0.006;        // lens distortion k1 (lens_distortion.hpp); < 0 barrel, 0 none
  double cameraRollDeg = 0.0;      // the camera turned about its axis: the grid turns by this in the image
  double maxTiltDeg = 2.0;         // the fish lies rotated by a seeded angle in ±maxTiltDeg
  double maxShiftMm = 4.0;         // ... and shifted from the grid centre by up to this much
  double blurSigmaPx = 1.2;        // optical blur (Gaussian)
  double lightFalloff = 0.22;      // brightness drops by up to this fraction (gradient + vignette)
  double noiseSigma = 2.0;         // read noise, grey levels of an 8-bit image
  double shotNoise = 0.02;         // shot noise: variance grows by this × level (8-bit levels)
  double shadowOffsetMm = 1.2;     // the fish's shadow on the paper, shifted down-right this far
  double shadowStrength = 0.10;    // ... darkening the paper by up to this fraction
  double edgeOpacity = 0.70;       // the fish's thin rim lets (1 − this) of the grid show through
  double edgeRampMm = 0.8;         // ... becoming opaque over this distance inside the outline
  int paperLevel = 228;            // reflectance, grey levels: paper,
  int gridLevel = 120;             // grid lines,
  int backLevel = 38;              // the fish's back (dorsal edge),
  int bellyLevel = 105;            // its belly (ventral edge),
  int paleLevel = 150;             // the centre of a pale patch
  int palePatches = 4;             // how many pale patches (seeded places and sizes)
  bool colour = false;             // RGB (a warm paper, blue-grey lines, a brown fish) or grey
  int bitDepth = 8;                // 8 or 16 bits per sample
  int supersample = 4;             // anti-aliasing of edges and lines: 1..8
  double cameraHeightMm = 0.0;     // parallax: the camera this far above the grid (0: none, the outline in the grid plane)
  double liftMm = 0.0;             // ... and the fish's lowest side this far above the grid (it floats)
};

enum class PhotoView {
  Lateral,  // the fish on its side: body (x, z), snout left, dorsal up
  Dorsal,   // seen from above: body (x, y), snout left, the fish's right (+y) up
};

// A rendered reference photo, lateral or dorsal (the name is the first view's).
struct LateralPhoto {
  PhotoView view = PhotoView::Lateral;
  int width = 0, height = 0;
  int channels = 1;                // 1 grey, 3 RGB
  int bitDepth = 8;                // 8: samples 0..255; 16: 0..65535
  std::vector<std::uint16_t> samples;  // row-major, channels interleaved (R, G, B)
  Eigen::Matrix3d bodyToGrid = Eigen::Matrix3d::Identity();   // homogeneous 2-D, body (x, z) mm (dorsal: (x, y)) → grid mm
  Eigen::Matrix3d gridToPixel = Eigen::Matrix3d::Identity();  // homography, grid mm → ideal (undistorted) pixel
  Eigen::Matrix3d bodyToPixel = Eigen::Matrix3d::Identity();  // gridToPixel · bodyToGrid
  RadialDistortion lens;                                      // ideal pixel → image pixel
  std::vector<Eigen::Vector2d> outlinePx;  // the silhouette in image pixels as the camera sees it (with the
                                           // parallax, if any; dense: 1000 points per rail)
  double cameraHeightMm = 0.0, liftMm = 0.0;           // the parallax (0: none), as rendered
  Eigen::Vector2d nadirGridMm = Eigen::Vector2d::Zero();  // the grid point under the image centre

  // Body (x, z) mm and grid mm → image pixel, through the homography and the lens, in the grid
  // plane (without the parallax).
  Eigen::Vector2d bodyToImage(const Eigen::Vector2d& body) const;
  Eigen::Vector2d gridToImage(const Eigen::Vector2d& grid) const;
  // The grey level at a pixel (channel average), 0..1 of the full scale.
  double grey(int column, int row) const;
};

// Renders the lateral silhouette of `body` (its centre, the middle of its bounding box, is
// placed at the grid centre before the tilt and shift). Throws an Input error for options out
// of range.
LateralPhoto renderLateralPhoto(const ParametricBody& body, const PhotoRenderOptions& options = {});
// The same seen from above: the dorsal silhouette (the width profile), shaded as the back
// (darkest along the midline, paler toward the flanks), with the eyes on both sides, the same
// pattern, grid and camera.
LateralPhoto renderDorsalPhoto(const ParametricBody& body, const PhotoRenderOptions& options = {});

// The outline's height above the grid along the body in a view, as the renderer's parallax
// uses it, plus the lift. Lateral: the fish lies level on its side, resting on its widest
// part, so its mid-plane (where the outline, the rails, lies) is the body's largest half-width
// above the grid everywhere. Dorsal: the widest point's height above the ventral edge at x.
class OutlineHeight {
 public:
  OutlineHeight(const ParametricBody& body, PhotoView view, double liftMm);
  double atMm(double x) const;  // at body x
  double maxMm() const { return max_; }

 private:
  const ParametricBody& body_;
  PhotoView view_;
  double liftMm_, restingHalfWidthMm_ = 0.0, max_ = 0.0;
};

// The body's largest half-width (its largest |y|), found on a 0.25 mm scan along x.
double largestHalfWidthMm(const ParametricBody& body);

// A grid large enough for the body: at least 15 mm of paper grid beyond its length and height
// each side, in whole grid steps (the defaults, 220 × 60 mm, for the 190 mm albifrons).
void fitGridToBody(PhotoRenderOptions& options, const BodyParameters& body);

// PNG (8 or 16 bit, grey or RGB); throws an Io error naming the path when it cannot be written.
void writePng(const LateralPhoto& photo, const std::filesystem::path& path);
// JPEG (8 bit only: a 16-bit photo is an Input error) at quality 1..100.
void writeJpeg(const LateralPhoto& photo, const std::filesystem::path& path, int quality = 90);

// Applies a homogeneous 2-D transform to a point.
Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p);

}  // namespace bodymodel
