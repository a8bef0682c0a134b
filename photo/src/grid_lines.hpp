#pragma once
// The printed grid's lines and intersections on a photo (private to the calibration).
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace bodymodel::photo::detail {

struct RidgePoint {
  Eigen::Vector2d p;       // sub-pixel centre of the line, pixels
  Eigen::Vector2d normal;  // across the line
  double strength = 0.0;   // −(second derivative across), darkness per px²
};

// A ridge point of a dark line and the pixel it was found at.
struct RidgeCandidate {
  RidgePoint ridge;
  int x = 0, y = 0;
};

// Ridge points of dark lines (Steger) at every pixel, in raster order: `levelled` is the photo
// levelled to its paper (darkness 1 − levelled, at least 0); sigmaPx: the smoothing scale. It
// needs no mask, so it runs beside the search for the fish (strongRidges applies that).
std::vector<RidgeCandidate> ridgeCandidates(const cv::Mat& levelled, double sigmaPx);

// The candidates at pixels where `excluded` is zero, without the weak ones (below 0.3 of the
// 99th percentile of their strength).
std::vector<RidgePoint> strongRidges(const std::vector<RidgeCandidate>& candidates, const cv::Mat& excluded);

// One grid line: offset s = p·normal as a polynomial of t = p·direction (both about the image
// centre), with its ridge points.
struct GridLine {
  Eigen::Vector2d direction, normal;
  Eigen::VectorXd poly;          // s(t), ascending powers
  std::vector<Eigen::Vector2d> points;
  double offsetAtCentre = 0.0;   // s(0)
  int index = 0;                 // position in its family, in grid steps
};

// The two families of lines (the ridge points' two dominant directions, about 90° apart),
// each line grouped and fitted. families[0] runs most nearly along the image x axis.
struct GridLines {
  std::vector<GridLine> family[2];
  double spacingPx = 0.0;        // median distance between neighbouring lines
};
GridLines groupGridLines(const std::vector<RidgePoint>& points, const Eigen::Vector2d& centre);

// An intersection of line a (family 0) and line b (family 1), refined from their points
// near it; false when either line is not seen near it.
struct Intersection {
  Eigen::Vector2d p;
  int along = 0, across = 0;     // the lines' indices (family 0, family 1)
};
std::vector<Intersection> intersectGridLines(const GridLines& lines, const Eigen::Vector2d& centre, const cv::Mat& excluded);

}  // namespace bodymodel::photo::detail
