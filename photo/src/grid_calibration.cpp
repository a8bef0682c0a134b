#include "bodymodel/photo/grid_calibration.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <future>

#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "grid_fit.hpp"
#include "grid_lines.hpp"
#include "paper.hpp"

namespace bodymodel::photo {
namespace {
constexpr double kFishLevel = 0.75;       // the fish, to be masked: darker than this share of the paper
constexpr double kFishAreaShare = 0.002;  // ... in regions at least this share of the photo

detail::PlaneToImage model(const GridCalibration& c) { return {c.gridToIdeal, c.k1, c.centre, c.radius}; }

[[noreturn]] void noGrid(const Image& image, const std::string& why) {
  throwInputError({image.source, 0, 0}, "no grid found on the photo: " + why +
                                            " (expected dark printed grid lines on light paper around the fish)");
}

// The fish and any other large dark region, widened so that the ridges of its edge are left out.
cv::Mat largeDarkRegions(const cv::Mat& normalized, double maxLineWidthPx) {
  const cv::Mat dark = detail::darkRegions(normalized, kFishLevel, maxLineWidthPx);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  cv::Mat mask(dark.size(), CV_8UC1, cv::Scalar(0));
  const double minArea = kFishAreaShare * dark.total();
  for (int k = 1; k < n; ++k)
    if (stats.at<int>(k, cv::CC_STAT_AREA) >= minArea) mask.setTo(255, labels == k);
  const int grow = 2 * static_cast<int>(std::ceil(maxLineWidthPx + 4.0)) + 1;
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(grow, grow)));
  return mask;
}
}  // namespace

Eigen::Vector2d GridCalibration::gridToImage(const Eigen::Vector2d& grid) const { return model(*this).image(grid); }
Eigen::Vector2d GridCalibration::imageToGrid(const Eigen::Vector2d& px) const { return model(*this).toGrid(px); }
Eigen::Vector2d GridCalibration::undistort(const Eigen::Vector2d& px) const { return model(*this).undistort(px); }

GridCalibration calibrateGrid(const Image& image, const GridCalibrationOptions& o) { return calibrateGrid(image, levelToPaper(image), o); }

GridCalibration calibrateGrid(const Image& image, const LevelledPhoto& levelled, const GridCalibrationOptions& o) {
  if (!(o.gridMm > 0.0) || !(o.centralFraction > 0.0) || o.centralFraction > 1.0 || !(o.maxLineWidthPx >= 2.0) ||
      !(o.outlierPx > 0.0) || o.minIntersections < 5)
    throwInputError({image.source, 0, 0}, "grid calibration options: spacing > 0, central fraction in (0, 1], line width >= 2 px, "
                                          "outlier limit > 0, at least 5 intersections");
  if (image.width < 16 || image.height < 16) noGrid(image, fmt::format("the photo is only {} x {} pixels", image.width, image.height));
  const cv::Mat normalized = detail::levelledView(levelled, image);
  // The lines' ridge points are found beside the mask of the fish, then masked.
  const double sigmaPx = std::clamp(0.25 * o.maxLineWidthPx, 1.0, 3.0);
  std::future<std::vector<detail::RidgeCandidate>> candidates =
      std::async(o.threads > 1 ? std::launch::async : std::launch::deferred, [&] { return detail::ridgeCandidates(normalized, sigmaPx); });
  const cv::Mat excluded = largeDarkRegions(normalized, o.maxLineWidthPx);
  const auto ridges = detail::strongRidges(candidates.get(), excluded);
  const Eigen::Vector2d centre(0.5 * (image.width - 1), 0.5 * (image.height - 1));
  const detail::GridLines lines = detail::groupGridLines(ridges, centre);
  if (lines.family[0].size() < 2 || lines.family[1].size() < 2)
    noGrid(image, fmt::format("{} line points, {} and {} lines in the two directions", ridges.size(), lines.family[0].size(),
                              lines.family[1].size()));
  std::vector<detail::Intersection> crossings = detail::intersectGridLines(lines, centre, excluded);
  const double radius = 0.5 * std::hypot(image.width, image.height);
  if (o.centralFraction < 1.0)
    std::erase_if(crossings, [&](const auto& c) { return (c.p - centre).norm() > o.centralFraction * radius; });
  if (static_cast<int>(crossings.size()) < o.minIntersections)
    noGrid(image, fmt::format("{} intersections of grid lines, at least {} needed", crossings.size(), o.minIntersections));

  // Grid mm: X across family 1 (left to right), Z up family 0 (bottom line Z = 0).
  int minAcross = crossings.front().across, maxAlong = crossings.front().along;
  for (const auto& c : crossings) minAcross = std::min(minAcross, c.across), maxAlong = std::max(maxAlong, c.along);
  std::vector<Eigen::Vector2d> grid, px;
  for (const auto& c : crossings) {
    grid.emplace_back((c.across - minAcross) * o.gridMm, (maxAlong - c.along) * o.gridMm);
    px.push_back(c.p);
  }

  // Robust fit: refit without the intersections far from the fit until the set holds.
  detail::PlaneToImage fit{detail::directLinearTransform(grid, px), 0.0, centre, radius};
  std::vector<char> used(grid.size(), 1);
  std::vector<double> residual(grid.size(), 0.0);
  for (int round = 0; round < 8; ++round) {
    std::vector<Eigen::Vector2d> g, p;
    for (std::size_t i = 0; i < grid.size(); ++i)
      if (used[i]) g.push_back(grid[i]), p.push_back(px[i]);
    if (static_cast<int>(g.size()) < o.minIntersections)
      noGrid(image, fmt::format("only {} of {} intersections agree with one grid", g.size(), grid.size()));
    fit = detail::refine(g, p, fit, false);
    if (o.radialDistortion) fit = detail::refine(g, p, fit, true);
    std::vector<double> sorted;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      residual[i] = (fit.image(grid[i]) - px[i]).norm();
      if (used[i]) sorted.push_back(residual[i]);
    }
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = std::max(o.outlierPx, 4.0 * 1.4826 * sorted[sorted.size() / 2]);
    bool changed = false;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const char keep = residual[i] <= limit;
      changed |= keep != used[i];
      used[i] = keep;
    }
    if (!changed) break;
  }

  GridCalibration c;
  c.source = image.source;
  c.gridMm = o.gridMm;
  c.gridToIdeal = fit.h;
  c.k1 = fit.k1;
  c.centre = centre;
  c.radius = radius;
  c.linesAlong = static_cast<int>(lines.family[0].size());
  c.linesAcross = static_cast<int>(lines.family[1].size());
  c.intersectionsFound = static_cast<int>(grid.size());
  double sumPx = 0.0, sumMm = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    c.intersections.push_back({grid[i], px[i], px[i] - fit.image(grid[i]), used[i] != 0});
    if (!used[i]) continue;
    ++c.intersectionsUsed;
    sumPx += residual[i] * residual[i];
    sumMm += (fit.toGrid(px[i]) - grid[i]).squaredNorm();
    c.maxPx = std::max(c.maxPx, residual[i]);
  }
  c.rmsPx = std::sqrt(sumPx / c.intersectionsUsed);
  c.rmsMm = std::sqrt(sumMm / c.intersectionsUsed);
  // Scale at the image centre: the square root of the area ratio of a small square there.
  const Eigen::Vector2d g0 = fit.toGrid(centre);
  const Eigen::Vector2d ex = fit.image(g0 + Eigen::Vector2d(0.5, 0.0)) - fit.image(g0 - Eigen::Vector2d(0.5, 0.0));
  const Eigen::Vector2d ez = fit.image(g0 + Eigen::Vector2d(0.0, 0.5)) - fit.image(g0 - Eigen::Vector2d(0.0, 0.5));
  c.pxPerMm = std::sqrt(std::abs(ex.x() * ez.y() - ex.y() * ez.x()));
  return c;
}

void checkGridSpacing(const std::string& photo, double gridMm, double photoLengthMm, double specimenLengthMm, double tolerance) {
  if (!(photoLengthMm > 0.0) || !(specimenLengthMm > 0.0) || !(gridMm > 0.0)) return;
  const double ratio = photoLengthMm / specimenLengthMm;
  if (std::abs(ratio - 1.0) <= tolerance) return;
  throwInputError({photo, 0, 0},
                  fmt::format("with a grid spacing of {:g} mm the fish on the photo is {:.1f} mm long, but the specimen is {:.1f} mm: "
                              "the grid spacing contradicts the body length (a spacing of {:.3g} mm would agree; set photos.grid_mm)",
                              gridMm, photoLengthMm, specimenLengthMm, gridMm / ratio));
}

}  // namespace bodymodel::photo
