#pragma once
// Shared by the calibration and the silhouette: the photo as an OpenCV matrix, the paper's
// uneven light divided out, and the coarse dark regions with the grid lines opened away.
#include <opencv2/core.hpp>

#include "bodymodel/photo/image.hpp"
#include "bodymodel/photo/paper_level.hpp"

namespace bodymodel::photo::detail {

cv::Mat toMat(const Image& image);  // CV_32FC1, a read-only view of the image's pixels (no copy)

// grey / paper level (photo::levelToPaper) into `out`, grey.total() floats, row-major.
void normalizedToPaper(const cv::Mat& grey, float* out);

// A read-only view of a levelled photo, after checking that it was levelled from `photo`
// (its size); an Internal error otherwise.
cv::Mat levelledView(const LevelledPhoto& levelled, const Image& photo);

// 255 where `normalized` is below `level`, after an opening that removes lines thinner than
// maxLineWidthPx (CV_8UC1).
cv::Mat darkRegions(const cv::Mat& normalized, double level, double maxLineWidthPx);

}  // namespace bodymodel::photo::detail
