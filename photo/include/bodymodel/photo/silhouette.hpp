#pragma once
// The fish's silhouette on a reference photo: the one large dark region on the grid paper,
// as a closed sub-pixel outline in pixels and in grid-plane mm.
//
// How: the paper's uneven light is divided out (the same estimate as the calibration); pixels
// well below the paper level are dark; an opening removes the grid lines (thinner than
// maxLineWidthPx), which also cuts lines that cross the fish's edge; the largest region is the
// fish and its holes (pale patches, highlights, the eye) are filled; each point of its boundary
// is then moved along the boundary's normal to where the grey level crosses half-way between
// the fish just inside and the paper just outside (the brightest paper nearby, so that a grid
// line or the slight shadow next to the edge does not pull it outward). With a calibration,
// boundary points whose edge falls on a grid line (within maxLineWidthPx/2 of where the
// calibration puts a line) are left out: where a line runs along or across the edge, the
// line's own edge could be taken for the fish's (a line along the edge widens the dark region
// by its width). The outline bridges these short gaps.
//
// Not handled here: a mirrored photo (the other side of the fish). Its outline looks like a
// valid one; the registration (which fits the model's lateral projection to it) detects it as
// the better fit of the mirrored projection.
#include <Eigen/Core>
#include <vector>

#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo {

struct SilhouetteOptions {
  double darkLevel = 0.75;       // dark: below this fraction of the local paper level
  double maxLineWidthPx = 9.0;   // grid lines thinner than this are opened away
  double minAreaFraction = 0.01; // a fish covers at least this share of the photo
  double secondBlobRatio = 0.2;  // a second dark region this large (vs the fish): two blobs
  double borderMarginPx = 2.0;   // a fish within this distance of the image border is cut by it
  double searchPx = 8.0;         // the sub-pixel search runs this far each side of the boundary (>= 5)
};

struct Silhouette {
  std::vector<Eigen::Vector2d> outlinePx;  // closed (first point not repeated), image pixels
  std::vector<Eigen::Vector2d> outlineMm;  // the same in grid-plane mm (through the calibration)
  double areaPx = 0.0;
  int refinedPercent = 0;                  // per cent of boundary points moved to sub-pixel
  int onGridLines = 0;                     // boundary points left out: a grid line lies on the edge there
};

// Throws an Input error naming the photo when there is no fish (no dark region large enough),
// two of them, or the fish touches the image border.
Silhouette findSilhouette(const Image& image, const GridCalibration& calibration, const SilhouetteOptions& options = {});
// The same in pixels only (outlineMm empty): for a photo without a grid.
Silhouette findSilhouettePx(const Image& image, const SilhouetteOptions& options = {});
// Both from the photo levelled once (levelToPaper) for the calibration and the silhouette.
Silhouette findSilhouette(const Image& image, const LevelledPhoto& levelled, const GridCalibration& calibration,
                          const SilhouetteOptions& options = {});
Silhouette findSilhouettePx(const Image& image, const LevelledPhoto& levelled, const SilhouetteOptions& options = {});
// The second half of findSilhouette: the pixel outline with the points whose edge lies on a grid
// line (where the calibration puts the lines) left out, and in grid-plane mm. findSilhouette is
// findSilhouettePx then this, so the pixel outline can be found beside the calibration.
Silhouette onTheGrid(Silhouette pixels, const Image& image, const GridCalibration& calibration, const SilhouetteOptions& options = {});

// The fish's length on the photo: the outline's extent in mm along its principal axis (0 without
// an outline in mm). For checkGridSpacing (grid_calibration.hpp).
double silhouetteLengthMm(const Silhouette& silhouette);

}  // namespace bodymodel::photo
