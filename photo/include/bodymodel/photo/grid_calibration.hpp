#pragma once
// Calibration of a reference photo against its printed line grid: finds the grid lines (a
// line grid, not a chessboard), their intersections with sub-pixel accuracy, and fits the
// plane-to-image mapping
//   image pixel = lens(H · [X, Z, 1]),   lens(q) = c + (q − c)(1 + k1·|q − c|²/r0²)
// with H a homography from grid-plane mm (X along the lines that run most nearly along the
// image's x axis, Z up the image; origin at the lowest, left-most intersection found) to ideal
// pixels, and one optional radial distortion term k1 about the image centre c (r0 = half the
// image diagonal). The fit is robust: intersections that disagree with it are left out.
//
// How: the paper's uneven light is divided out; the fish (the large dark region) is masked;
// ridge points of the grid lines are found to sub-pixel accuracy (Steger: the zero of the
// first derivative across the line, from the Hessian of the smoothed darkness); they are
// grouped into the two families of lines and into single lines; each line is fitted with a
// cubic (the lens bends straight lines slightly); neighbouring lines are intersected where both
// are seen; the intersections are numbered by the lines' order and spacing.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bodymodel/photo/image.hpp"
#include "bodymodel/photo/paper_level.hpp"

namespace bodymodel::photo {

struct GridCalibrationOptions {
  double gridMm = 10.0;          // spacing of the printed lines (from the recipe)
  bool radialDistortion = true;  // fit k1; false: a plain homography
  double centralFraction = 1.0;  // use only intersections within this fraction of the half
                                 // diagonal from the image centre (0 < f <= 1; 1: all)
  double maxLineWidthPx = 9.0;   // grid lines are thinner than this on the photo
  double outlierPx = 0.6;        // an intersection farther than this (or 4 robust sigmas, if
                                 // more) from the fit is left out
  int minIntersections = 12;     // fewer usable intersections: "no grid found"
  int threads = 2;               // > 1: the grid lines are found beside the mask of the fish
                                 // on a second thread (the result is the same)
};

// One numbered intersection of the grid lines and how well the fitted mapping meets it.
struct GridIntersection {
  Eigen::Vector2d gridMm = Eigen::Vector2d::Zero();      // its place on the grid
  Eigen::Vector2d imagePx = Eigen::Vector2d::Zero();     // where it was found on the photo
  Eigen::Vector2d residualPx = Eigen::Vector2d::Zero();  // found − fitted, image pixels
  bool used = false;                                     // kept by the robust fit
};

struct GridCalibration {
  std::string source;
  double gridMm = 10.0;
  Eigen::Matrix3d gridToIdeal = Eigen::Matrix3d::Identity();  // H: grid mm → ideal pixel
  double k1 = 0.0;                                            // radial term (0 when not fitted)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();           // c, pixels
  double radius = 1.0;                                        // r0, pixels
  double rmsPx = 0.0;                // RMS residual of the intersections used, pixels
  double maxPx = 0.0;                // their largest residual, pixels
  double rmsMm = 0.0;                // the same residuals in the grid plane, mm
  double pxPerMm = 0.0;              // mean scale at the image centre
  int intersectionsFound = 0;        // numbered intersections
  int intersectionsUsed = 0;         // ... that the fit kept
  double shareUsed() const { return intersectionsFound ? double(intersectionsUsed) / intersectionsFound : 0.0; }
  int linesAlong = 0, linesAcross = 0;  // grid lines seen: along X (constant Z), across (constant X)
  std::vector<GridIntersection> intersections;  // every numbered intersection (used or not)

  Eigen::Vector2d gridToImage(const Eigen::Vector2d& gridMm) const;
  Eigen::Vector2d imageToGrid(const Eigen::Vector2d& imagePx) const;
  Eigen::Vector2d undistort(const Eigen::Vector2d& imagePx) const;  // image → ideal pixel
};

// Throws an Input error naming the photo when no grid is found (too few lines or
// intersections, or too few of them agree with one grid), or when the options are out of range.
GridCalibration calibrateGrid(const Image& image, const GridCalibrationOptions& options = {});
// The same from the photo levelled once (levelToPaper) for the calibration and the silhouette.
GridCalibration calibrateGrid(const Image& image, const LevelledPhoto& levelled, const GridCalibrationOptions& options = {});

// A grid spacing that contradicts the body length: with the recipe's spacing the photo makes
// the fish `photoLengthMm` long, the digitized specimen is `specimenLengthMm`. Throws an Input
// error naming the photo and the spacing that would agree when they differ by more than
// `tolerance` (a fraction; the registration's finer 2 % check is separate).
void checkGridSpacing(const std::string& photo, double gridMm, double photoLengthMm, double specimenLengthMm,
                      double tolerance = 0.2);

}  // namespace bodymodel::photo
