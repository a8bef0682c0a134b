#pragma once
// Rendered photos with their truth, for the photo stages' tests: the simulator's photo as a
// photo::Image, and distances between outlines.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "bodymodel/photo/image.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/photo_render.hpp"

namespace bodymodel::phototest {

inline const ParametricBody& truthBody() {
  static const ParametricBody body;
  return body;
}

// The rendered photo as the photo stages see it (grey 0..1: the channels' mean).
inline photo::Image asImage(const LateralPhoto& p, const char* name = "rendered.png") {
  photo::Image image;
  image.source = name;
  image.width = p.width;
  image.height = p.height;
  image.channels = p.channels;
  image.bitDepth = p.bitDepth;
  image.grey.resize(static_cast<std::size_t>(p.width) * p.height);
  for (int r = 0; r < p.height; ++r)
    for (int c = 0; c < p.width; ++c) image.grey[static_cast<std::size_t>(r) * p.width + c] = static_cast<float>(p.grey(c, r));
  return image;
}

// Distance from q to the closed polygon.
inline double distanceToPolygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& polygon) {
  double best = 1e300;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * ab - q).squaredNorm());
  }
  return std::sqrt(best);
}

// Mean distance of `points` to `polygon`.
inline double meanDistance(const std::vector<Eigen::Vector2d>& points, const std::vector<Eigen::Vector2d>& polygon) {
  double sum = 0.0;
  for (const auto& p : points) sum += distanceToPolygon(p, polygon);
  return points.empty() ? 1e300 : sum / points.size();
}

}  // namespace bodymodel::phototest
