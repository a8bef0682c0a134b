#pragma once
// The before/after figure of the photo correction (correction.png among the build outputs):
// the photo, dimmed, with the fish's silhouette found on it, the model's lateral outline
// before and after the correction, and the grid calibration's residual at every intersection
// (magnified, so that sub-pixel residuals can be seen), a legend and a scale bar underneath.
//
// The outlines are closed polylines in grid-plane mm (the calibration maps them to the photo).
// They are drawn where the camera sees them: a model outline corrected for parallax
// (parallax.hpp) goes back through applyParallax before it is drawn over the photo.
// The figure is encoded as PNG; the same inputs give the same bytes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bodymodel/photo/grid_calibration.hpp"
#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo {

struct CorrectionFigureOptions {
  int maxWidthPx = 1600;                 // the photo is downscaled to at most this width (never enlarged)
  double residualMagnification = 200.0;  // grid residuals are drawn this many times their length
  int lineThicknessPx = 2;               // outlines and residual vectors, figure pixels
};

// The colours (8-bit B, G, R) of the figure's marks; the photo itself is grey and dimmed
// below all of them, so each mark's pixels can be told by its colour.
struct CorrectionFigureColours {
  static constexpr unsigned char silhouette[3] = {255, 255, 255};  // white: the photo's silhouette
  static constexpr unsigned char before[3] = {40, 40, 255};        // red: the model before the correction
  static constexpr unsigned char after[3] = {60, 230, 60};         // green: the model after it
  static constexpr unsigned char residual[3] = {255, 60, 255};     // magenta: residuals of the intersections used
  static constexpr unsigned char outlier[3] = {0, 160, 255};       // orange: of those the fit left out
};

struct CorrectionFigure {
  std::string png;           // the encoded figure
  int width = 0, height = 0; // figure pixels: the photo panel and the legend strip under it
  int photoHeight = 0;       // the photo panel's height (the legend strip follows)
  double scale = 1.0;        // figure pixels per photo pixel: figure = (photo + ½)·scale − ½
};

// Throws an Input error naming the photo for an empty photo or options out of range.
CorrectionFigure renderCorrectionFigure(const Image& photo, const GridCalibration& calibration,
                                        const std::vector<Eigen::Vector2d>& silhouettePx,
                                        const std::vector<Eigen::Vector2d>& beforeMm,
                                        const std::vector<Eigen::Vector2d>& afterMm,
                                        const CorrectionFigureOptions& options = {});

}  // namespace bodymodel::photo
