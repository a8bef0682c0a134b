#include "paper.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"

namespace bodymodel::photo::detail {
namespace {
constexpr int kBlockPx = 32;
constexpr double kPaperPercentile = 0.9;
constexpr double kBelowFit = 0.9;  // a block this far below the smooth fit is not paper

// The 10 monomials of a cubic in (x, y), both scaled to about [-1, 1].
Eigen::Matrix<double, 10, 1> cubicTerms(double x, double y) {
  Eigen::Matrix<double, 10, 1> t;
  t << 1, x, y, x * x, x * y, y * y, x * x * x, x * x * y, x * y * y, y * y * y;
  return t;
}
}  // namespace

cv::Mat toMat(const Image& image) {
  // The matrix only reads the pixels: no copy of a photo of many megapixels.
  return cv::Mat(image.height, image.width, CV_32FC1, const_cast<float*>(image.grey.data()));
}

void normalizedToPaper(const cv::Mat& grey, float* out) {
  const int bx = std::max(1, (grey.cols + kBlockPx - 1) / kBlockPx), by = std::max(1, (grey.rows + kBlockPx - 1) / kBlockPx);
  cv::Mat blocks(by, bx, CV_64FC1);
  std::vector<float> values;
  for (int j = 0; j < by; ++j) {
    for (int i = 0; i < bx; ++i) {
      const cv::Rect r(i * kBlockPx, j * kBlockPx, std::min(kBlockPx, grey.cols - i * kBlockPx), std::min(kBlockPx, grey.rows - j * kBlockPx));
      values.clear();  // the block's pixels row by row
      for (int y = r.y; y < r.y + r.height; ++y) values.insert(values.end(), grey.ptr<float>(y) + r.x, grey.ptr<float>(y) + r.x + r.width);
      const auto k = values.begin() + static_cast<std::ptrdiff_t>(kPaperPercentile * (values.size() - 1));
      std::nth_element(values.begin(), k, values.end());
      blocks.at<double>(j, i) = *k;
    }
  }
  // A smooth cubic through the paper blocks, refitted without the blocks far below it.
  std::vector<char> paper(static_cast<std::size_t>(bx) * by, 1);
  const auto scaled = [&](int i, int j) { return std::pair((2.0 * i + 1) / bx - 1.0, (2.0 * j + 1) / by - 1.0); };
  Eigen::Matrix<double, 10, 1> coefficients = Eigen::Matrix<double, 10, 1>::Zero();
  for (int round = 0; round < 6; ++round) {
    Eigen::MatrixXd a(bx * by, 10);
    Eigen::VectorXd b(bx * by);
    int n = 0;
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i)
        if (paper[static_cast<std::size_t>(j) * bx + i]) {
          const auto [x, y] = scaled(i, j);
          a.row(n) = cubicTerms(x, y).transpose();
          b(n++) = blocks.at<double>(j, i);
        }
    if (n < 10) break;
    coefficients = a.topRows(n).colPivHouseholderQr().solve(b.head(n));
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        const auto [x, y] = scaled(i, j);
        paper[static_cast<std::size_t>(j) * bx + i] = blocks.at<double>(j, i) >= kBelowFit * cubicTerms(x, y).dot(coefficients);
      }
  }
  for (int j = 0; j < by; ++j)
    for (int i = 0; i < bx; ++i)
      if (!paper[static_cast<std::size_t>(j) * bx + i]) {
        const auto [x, y] = scaled(i, j);
        blocks.at<double>(j, i) = cubicTerms(x, y).dot(coefficients);
      }
  cv::GaussianBlur(blocks, blocks, cv::Size(3, 3), 0.8, 0.8, cv::BORDER_REPLICATE);
  // Block centres at (i + ½)·32: interpolate on a grid padded to whole blocks, then crop.
  cv::Mat level;
  cv::resize(blocks, level, cv::Size(bx * kBlockPx, by * kBlockPx), 0, 0, cv::INTER_LINEAR);
  level = level(cv::Rect(0, 0, grey.cols, grey.rows));
  // One pass, in double as the level is, straight into the caller's pixels: no photo-sized
  // temporaries to allocate and fault in.
  for (int y = 0; y < grey.rows; ++y) {
    const float* in = grey.ptr<float>(y);
    const double* paperLevel = level.ptr<double>(y);
    float* row = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(grey.cols);
    for (int x = 0; x < grey.cols; ++x) row[x] = static_cast<float>(static_cast<double>(in[x]) / std::max(paperLevel[x], 1e-3));
  }
}

cv::Mat levelledView(const LevelledPhoto& levelled, const Image& photo) {
  if (levelled.width != photo.width || levelled.height != photo.height ||
      levelled.grey.size() != static_cast<std::size_t>(photo.width) * static_cast<std::size_t>(photo.height))
    throw Error(ErrorKind::Internal, fmt::format("the levelled photo ({} x {}) is not of {} ({} x {})", levelled.width, levelled.height, photo.source,
                                   photo.width, photo.height));
  return cv::Mat(levelled.height, levelled.width, CV_32FC1, const_cast<float*>(levelled.grey.data()));
}

cv::Mat darkRegions(const cv::Mat& normalized, double level, double maxLineWidthPx) {
  cv::Mat dark;
  cv::compare(normalized, level, dark, cv::CMP_LT);
  const int size = 2 * static_cast<int>(std::ceil(0.5 * maxLineWidthPx)) + 1;
  cv::morphologyEx(dark, dark, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
  return dark;
}

}  // namespace bodymodel::photo::detail

namespace bodymodel::photo {

LevelledPhoto levelToPaper(const Image& photo) {
  LevelledPhoto out;
  out.width = photo.width, out.height = photo.height;
  if (photo.width <= 0 || photo.height <= 0) return out;
  out.grey.resize(static_cast<std::size_t>(photo.width) * static_cast<std::size_t>(photo.height));
  detail::normalizedToPaper(detail::toMat(photo), out.grey.data());
  return out;
}

}  // namespace bodymodel::photo
