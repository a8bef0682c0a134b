#pragma once
// Shared by the calibration and the silhouette: the photo as an OpenCV matrix, the paper's
// uneven light divided out, and the coarse dark regions with the grid lines opened away.
#include <opencv2/core.hpp>

#include "bodymodel/photo/image.hpp"

namespace bodymodel::photo::detail {

cv::Mat toMat(const Image& image);  // CV_32FC1, a copy

// grey / paper level: the paper is about 1 everywhere, however uneven the light. The paper
// level is the bright end (90th percentile) of 32 × 32 blocks; blocks well below a smooth fit
// through them (the fish) take the fit's value instead; then it is smoothed and interpolated.
cv::Mat normalizedToPaper(const cv::Mat& grey);

// 255 where `normalized` is below `level`, after an opening that removes lines thinner than
// maxLineWidthPx (CV_8UC1).
cv::Mat darkRegions(const cv::Mat& normalized, double level, double maxLineWidthPx);

}  // namespace bodymodel::photo::detail
