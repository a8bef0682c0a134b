#include "bodymodel/photo/silhouette.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "paper.hpp"

namespace bodymodel::photo {
namespace {
[[noreturn]] void fail(const Image& image, const std::string& what) { throwInputError({image.source, 0, 0}, what); }

double sample(const cv::Mat& m, const Eigen::Vector2d& q) {
  const double x = std::clamp(q.x(), 0.0, m.cols - 1.001), y = std::clamp(q.y(), 0.0, m.rows - 1.001);
  const int c = static_cast<int>(x), r = static_cast<int>(y);
  const double fx = x - c, fy = y - r;
  const float* a = m.ptr<float>(r);
  const float* b = m.ptr<float>(r + 1);
  return (1 - fy) * ((1 - fx) * a[c] + fx * a[c + 1]) + fy * ((1 - fx) * b[c] + fx * b[c + 1]);
}

// Distance (px) from every pixel to the nearest grid line's centre, the lines drawn where the
// calibration puts them (over the whole photo; where no line is printed nothing is lost).
cv::Mat distanceToGridLines(const Image& image, const GridCalibration& c) {
  cv::Mat lines(image.height, image.width, CV_8UC1, cv::Scalar(0));
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(image.width - 1, 0), Eigen::Vector2d(0, image.height - 1),
                                       Eigen::Vector2d(image.width - 1, image.height - 1)}) {
    const Eigen::Vector2d g = c.imageToGrid(corner);
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], g(k)), hi[k] = std::max(hi[k], g(k));
  }
  for (int k = 0; k < 2; ++k) lo[k] = std::floor(lo[k] / c.gridMm - 1.0) * c.gridMm, hi[k] = std::ceil(hi[k] / c.gridMm + 1.0) * c.gridMm;
  // A calibration that puts thousands of lines on the photo is none to trust here: no rule.
  if (!((hi[0] - lo[0]) / c.gridMm < 2000.0 && (hi[1] - lo[1]) / c.gridMm < 2000.0)) return {};
  const auto draw = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int steps = std::max(2, static_cast<int>(std::ceil((b - a).norm())));
    std::vector<cv::Point> points;
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d q = c.gridToImage(a + (b - a) * (double(i) / steps));
      points.emplace_back(static_cast<int>(std::lround(q.x() * 16.0)), static_cast<int>(std::lround(q.y() * 16.0)));
    }
    cv::polylines(lines, points, false, cv::Scalar(255), 1, cv::LINE_8, 4);
  };
  for (double x = lo[0]; x <= hi[0] + 1e-9; x += c.gridMm) draw({x, lo[1]}, {x, hi[1]});
  for (double z = lo[1]; z <= hi[1] + 1e-9; z += c.gridMm) draw({lo[0], z}, {hi[0], z});
  cv::Mat distance;
  cv::distanceTransform(lines == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return distance;
}

// The fish's region: the largest dark region, its holes filled; errors for none, two, or cut.
cv::Mat fishRegion(const Image& image, const cv::Mat& normalized, const SilhouetteOptions& o) {
  const cv::Mat dark = detail::darkRegions(normalized, o.darkLevel, o.maxLineWidthPx);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  std::vector<std::pair<int, int>> byArea;  // (area, label)
  for (int k = 1; k < n; ++k) byArea.emplace_back(stats.at<int>(k, cv::CC_STAT_AREA), k);
  std::sort(byArea.rbegin(), byArea.rend());
  const double minArea = o.minAreaFraction * image.width * image.height;
  if (byArea.empty() || byArea[0].first < minArea)
    fail(image, fmt::format("no fish found on the photo: no dark region covers {:.0f} % of it (largest: {:.2f} %); "
                            "expected one dark fish on the light grid paper",
                            100.0 * o.minAreaFraction, byArea.empty() ? 0.0 : 100.0 * byArea[0].first / (image.width * image.height)));
  if (byArea.size() > 1 && byArea[1].first >= o.secondBlobRatio * byArea[0].first) {
    const auto centreOf = [&](int k) { return fmt::format("({:.0f}, {:.0f})", centroids.at<double>(k, 0), centroids.at<double>(k, 1)); };
    fail(image, fmt::format("two dark blobs on the photo, of {} and {} pixels around pixels {} and {}: expected one fish",
                            byArea[0].first, byArea[1].first, centreOf(byArea[0].second), centreOf(byArea[1].second)));
  }
  const int k = byArea[0].second;
  const int x0 = stats.at<int>(k, cv::CC_STAT_LEFT), y0 = stats.at<int>(k, cv::CC_STAT_TOP);
  const int x1 = x0 + stats.at<int>(k, cv::CC_STAT_WIDTH) - 1, y1 = y0 + stats.at<int>(k, cv::CC_STAT_HEIGHT) - 1;
  const int m = static_cast<int>(std::ceil(o.borderMarginPx));
  if (x0 <= m || y0 <= m || x1 >= image.width - 1 - m || y1 >= image.height - 1 - m)
    fail(image, fmt::format("the fish is cut by the image border (it reaches pixels {}..{} x {}..{} of {} x {}): "
                            "photograph it whole, with paper all around",
                            x0, x1, y0, y1, image.width, image.height));
  cv::Mat fish = labels == k;
  // Fill the holes: everything not reachable from outside the fish is the fish.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(fish.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  fish.setTo(0);
  cv::drawContours(fish, contours, -1, cv::Scalar(255), cv::FILLED);
  return fish;
}

double enclosedArea(const std::vector<Eigen::Vector2d>& outline) {
  double area = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const auto& a = outline[i];
    const auto& b = outline[(i + 1) % outline.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(area);
}

// The outline, every boundary point moved to its sub-pixel edge where the step is clear.
Silhouette outline(const Image& image, const LevelledPhoto& levelled, const SilhouetteOptions& o) {
  if (!(o.darkLevel > 0.0 && o.darkLevel < 1.0) || !(o.maxLineWidthPx >= 1.0) || !(o.minAreaFraction > 0.0) ||
      !(o.secondBlobRatio > 0.0) || !(o.searchPx >= 5.0))
    throwInputError({image.source, 0, 0}, "silhouette options out of range");
  const cv::Mat normalized = detail::levelledView(levelled, image);
  const cv::Mat fish = fishRegion(image, normalized, o);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(fish.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto& boundary = *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  const int n = static_cast<int>(boundary.size());
  Silhouette s;
  int refined = 0;
  const double step = 0.25;
  const int samples = static_cast<int>(std::lround(o.searchPx / step));
  std::vector<double> profile(2 * samples + 1);
  for (int i = 0; i < n; ++i) {
    // The boundary pixel and its outward normal from a smoothed tangent (± 4 boundary pixels).
    const Eigen::Vector2d p(boundary[i].x, boundary[i].y);
    Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
    for (int k = 1; k <= 4; ++k) {
      const cv::Point a = boundary[(i + k) % n], b = boundary[(i - k + n) % n];
      tangent += Eigen::Vector2d(a.x - b.x, a.y - b.y);
    }
    Eigen::Vector2d edge = p;
    if (tangent.norm() > 1e-9) {
      tangent.normalize();
      Eigen::Vector2d normal(tangent.y(), -tangent.x());
      // Point it outward: a step along it must leave the fish.
      const Eigen::Vector2d probe = p + 2.0 * normal;
      const int px = std::clamp(static_cast<int>(std::lround(probe.x())), 0, fish.cols - 1);
      const int py = std::clamp(static_cast<int>(std::lround(probe.y())), 0, fish.rows - 1);
      if (fish.at<std::uint8_t>(py, px)) normal = -normal;
      for (int k = -samples; k <= samples; ++k) profile[k + samples] = sample(normalized, p + (k * step) * normal);
      // Inside: the fish just inside (median of 2..4 px in); outside: the brightest paper 3..searchPx out.
      std::vector<double> in(profile.begin() + samples - static_cast<int>(4 / step), profile.begin() + samples - static_cast<int>(2 / step) + 1);
      std::nth_element(in.begin(), in.begin() + in.size() / 2, in.end());
      const double inside = in[in.size() / 2];
      const double outside = *std::max_element(profile.begin() + samples + static_cast<int>(3 / step), profile.end());
      const double level = 0.5 * (inside + outside);
      if (outside - inside > 0.15) {
        // The crossing of `level` nearest the pixel boundary position.
        double best = 1e300;
        for (int k = 0; k < 2 * samples; ++k) {
          const double a = profile[k] - level, b = profile[k + 1] - level;
          if ((a < 0.0) != (b < 0.0)) {
            const double t = ((k - samples) + a / (a - b)) * step;
            if (std::abs(t) < std::abs(best)) best = t;
          }
        }
        if (std::abs(best) <= 0.5 * o.searchPx) {
          edge = p + best * normal;
          ++refined;
        }
      }
    }
    s.outlinePx.push_back(edge);
  }
  s.refinedPercent = n ? static_cast<int>(std::lround(100.0 * refined / n)) : 0;
  s.areaPx = enclosedArea(s.outlinePx);
  return s;
}

}  // namespace

double silhouetteLengthMm(const Silhouette& s) {
  if (s.outlineMm.size() < 2) return 0.0;
  // The principal axis of the outline points; the length is their extent along it.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : s.outlineMm) mean += p;
  mean /= static_cast<double>(s.outlineMm.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : s.outlineMm) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const Eigen::Vector2d axis = eigen.eigenvectors().col(1);  // the largest eigenvalue's
  double lo = 1e300, hi = -1e300;
  for (const auto& p : s.outlineMm) lo = std::min(lo, (p - mean).dot(axis)), hi = std::max(hi, (p - mean).dot(axis));
  return hi - lo;
}

Silhouette findSilhouettePx(const Image& image, const SilhouetteOptions& options) { return outline(image, levelToPaper(image), options); }
Silhouette findSilhouettePx(const Image& image, const LevelledPhoto& levelled, const SilhouetteOptions& options) {
  return outline(image, levelled, options);
}

// Points whose edge lies on a grid line are left out: there the line, not the fish, may make
// the grey level's step.
Silhouette onTheGrid(Silhouette pixels, const Image& image, const GridCalibration& calibration, const SilhouetteOptions& o) {
  const cv::Mat lineDistance = distanceToGridLines(image, calibration);
  Silhouette s = std::move(pixels);
  if (!lineDistance.empty()) {
    std::vector<Eigen::Vector2d> kept;
    kept.reserve(s.outlinePx.size());
    for (const Eigen::Vector2d& edge : s.outlinePx) {
      const int ex = std::clamp(static_cast<int>(std::lround(edge.x())), 0, lineDistance.cols - 1);
      const int ey = std::clamp(static_cast<int>(std::lround(edge.y())), 0, lineDistance.rows - 1);
      if (lineDistance.at<float>(ey, ex) <= 0.5 * o.maxLineWidthPx) ++s.onGridLines;
      else kept.push_back(edge);
    }
    s.outlinePx = std::move(kept);
    s.areaPx = enclosedArea(s.outlinePx);
  }
  s.outlineMm.clear();
  s.outlineMm.reserve(s.outlinePx.size());
  for (const auto& p : s.outlinePx) s.outlineMm.push_back(calibration.imageToGrid(p));
  return s;
}

Silhouette findSilhouette(const Image& image, const GridCalibration& calibration, const SilhouetteOptions& options) {
  return onTheGrid(findSilhouettePx(image, options), image, calibration, options);
}
Silhouette findSilhouette(const Image& image, const LevelledPhoto& levelled, const GridCalibration& calibration,
                          const SilhouetteOptions& options) {
  return onTheGrid(findSilhouettePx(image, levelled, options), image, calibration, options);
}

}  // namespace bodymodel::photo
