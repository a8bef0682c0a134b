#pragma once
// The simulated camera's lens distortion: one radial term about the image centre,
//   image = c + (ideal − c)·(1 + k1·r²),   r = |ideal − c| / r0,
// c the image centre ((width − 1)/2, (height − 1)/2) and r0 half the image diagonal, so k1 is
// the relative displacement at the corners (k1 < 0: barrel).
#include <Eigen/Core>

namespace bodymodel {

struct RadialDistortion {
  double k1 = 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // pixels
  double radius = 1.0;                               // r0, pixels

  // For an image of width × height pixels, centred.
  static RadialDistortion centred(double k1, int width, int height);
  Eigen::Vector2d distort(const Eigen::Vector2d& ideal) const;
  // The inverse, by fixed-point iteration (converges for |k1| < 0.2 inside the image).
  Eigen::Vector2d undistort(const Eigen::Vector2d& image) const;
};

}  // namespace bodymodel
