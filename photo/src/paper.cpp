#include "paper.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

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
  cv::Mat m(image.height, image.width, CV_32FC1);
  std::copy(image.grey.begin(), image.grey.end(), m.ptr<float>(0));
  return m;
}

cv::Mat normalizedToPaper(const cv::Mat& grey) {
  const int bx = std::max(1, (grey.cols + kBlockPx - 1) / kBlockPx), by = std::max(1, (grey.rows + kBlockPx - 1) / kBlockPx);
  cv::Mat blocks(by, bx, CV_64FC1);
  std::vector<float> values;
  for (int j = 0; j < by; ++j) {
    for (int i = 0; i < bx; ++i) {
      const cv::Rect r(i * kBlockPx, j * kBlockPx, std::min(kBlockPx, grey.cols - i * kBlockPx), std::min(kBlockPx, grey.rows - j * kBlockPx));
      const cv::Mat block = grey(r);
      values.assign(block.begin<float>(), block.end<float>());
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
  cv::Mat out;
  grey.convertTo(out, CV_64F);
  cv::divide(out, cv::max(level, 1e-3), out);
  out.convertTo(out, CV_32F);
  return out;
}

cv::Mat darkRegions(const cv::Mat& normalized, double level, double maxLineWidthPx) {
  cv::Mat dark;
  cv::compare(normalized, level, dark, cv::CMP_LT);
  const int size = 2 * static_cast<int>(std::ceil(0.5 * maxLineWidthPx)) + 1;
  cv::morphologyEx(dark, dark, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size)));
  return dark;
}

}  // namespace bodymodel::photo::detail
