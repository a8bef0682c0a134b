#pragma once
// The plane-to-image model of the calibration and its least-squares fit (private).
//   image = c + (q − c)(1 + k1·|q − c|²/r0²),   q = H · [X, Z, 1] (dehomogenized)
#include <Eigen/Core>
#include <vector>

namespace bodymodel::photo::detail {

struct PlaneToImage {
  Eigen::Matrix3d h = Eigen::Matrix3d::Identity();
  double k1 = 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1.0;

  Eigen::Vector2d ideal(const Eigen::Vector2d& grid) const;
  Eigen::Vector2d image(const Eigen::Vector2d& grid) const;
  Eigen::Vector2d undistort(const Eigen::Vector2d& image) const;
  Eigen::Vector2d toGrid(const Eigen::Vector2d& image) const;
};

// Homography by the normalized direct linear transform (no distortion).
Eigen::Matrix3d directLinearTransform(const std::vector<Eigen::Vector2d>& grid, const std::vector<Eigen::Vector2d>& image);

// Levenberg–Marquardt on the pixel residuals, from `start`; k1 is fitted when withK1.
PlaneToImage refine(const std::vector<Eigen::Vector2d>& grid, const std::vector<Eigen::Vector2d>& image, PlaneToImage start,
                    bool withK1);

}  // namespace bodymodel::photo::detail
