#include "bodymodel/simulate/lens_distortion.hpp"

#include <cmath>

namespace bodymodel {

RadialDistortion RadialDistortion::centred(double k1, int width, int height) {
  RadialDistortion d;
  d.k1 = k1;
  d.centre = Eigen::Vector2d(0.5 * (width - 1), 0.5 * (height - 1));
  d.radius = 0.5 * std::hypot(width, height);
  return d;
}

Eigen::Vector2d RadialDistortion::distort(const Eigen::Vector2d& ideal) const {
  const Eigen::Vector2d d = ideal - centre;
  return centre + d * (1.0 + k1 * d.squaredNorm() / (radius * radius));
}

Eigen::Vector2d RadialDistortion::undistort(const Eigen::Vector2d& image) const {
  const Eigen::Vector2d d = image - centre;
  Eigen::Vector2d u = d;
  for (int i = 0; i < 30; ++i) u = d / (1.0 + k1 * u.squaredNorm() / (radius * radius));
  return centre + u;
}

}  // namespace bodymodel
