#pragma once
// Parallax of a reference photo: the fish's outline (its widest extent, the rails on a side
// photo) lies above the grid plane the calibration measures — about half the fish's width
// when it lies on its side, more when it floats above the grid — and so closer to the camera.
// A camera at height D above the grid, looking down, sees a point at height d at
//   seen = c + (p − c)·D/(D − d)          (c: the camera's nadir on the grid)
// on the grid, magnified about c. correctParallax undoes it: it maps an outline found on the
// photo (grid-plane mm) to the plane of the fish's widest extent,
//   p = c + (seen − c)·(D − d)/D,
// with d = the local half-width (from a width profile along the body) + the lift.
// applyParallax is the inverse, for drawing a model outline where the camera sees it.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "bodymodel/photo/grid_calibration.hpp"

namespace bodymodel::photo {

// The fish's half-width along its body axis on the grid (the pipeline gives the model's).
struct WidthProfile {
  Eigen::Vector2d snoutMm = Eigen::Vector2d::Zero();  // the body axis on the grid: its snout end
  Eigen::Vector2d tailMm = Eigen::Vector2d::Zero();   // ... and its tail end
  std::vector<double> alongMm;                        // stations, mm from the snout along the axis, increasing
  std::vector<double> halfWidthMm;                    // the half-width at each (>= 0)

  // At a grid point: linear in its projection onto the axis, the end values beyond the ends.
  double at(const Eigen::Vector2d& gridMm) const;
};

struct ParallaxOptions {
  double cameraHeightMm = 0.0;             // D: the camera's centre above the grid plane (> 0; the recipe gives it)
  double liftMm = 0.0;                     // the fish's lowest side above the grid (it floats), added to every height
  std::optional<Eigen::Vector2d> nadirMm;  // c, grid mm; default: the grid point under the image centre
};

// The outline's shift on the grid is d/(D − d)·|p − c|: with D = 300 mm and d = 6 mm, 2.0 mm
// at 100 mm from the nadir.
//
// Throws an Input error naming the photo when the camera height is not positive or not above
// twice the outline's height, or the profile is unusable (fewer than two stations, sizes that
// differ, stations not increasing, a negative width, the snout on the tail).
std::vector<Eigen::Vector2d> correctParallax(const std::vector<Eigen::Vector2d>& seenMm, const GridCalibration& calibration,
                                             const WidthProfile& profile, const ParallaxOptions& options);
std::vector<Eigen::Vector2d> applyParallax(const std::vector<Eigen::Vector2d>& railPlaneMm, const GridCalibration& calibration,
                                           const WidthProfile& profile, const ParallaxOptions& options);

}  // namespace bodymodel::photo
