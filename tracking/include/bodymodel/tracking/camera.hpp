#pragma once
// The tracking side's check of a fit: a posed wireframe drawn over a video frame through a
// pinhole camera given as a 3×4 projection matrix P = K [R | t] (pixels from mm):
//   [u·w, v·w, w]ᵀ = P · [X, Y, Z, 1]ᵀ,   pixel = (u, v) = (column, row), origin at the top-left
//   pixel's centre, w > 0 in front of the camera.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "bodymodel/mesh.hpp"

namespace bodymodel::tracking {

using ProjectionMatrix = Eigen::Matrix<double, 3, 4>;

// The pixel of point X, or nothing when X is not in front of the camera (w ≤ 0).
std::optional<Eigen::Vector2d> projectPoint(const ProjectionMatrix& P, const Eigen::Vector3d& X);

// An 8-bit RGB image, rows top to bottom.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width · height · 3
};

struct WireframeStyle {
  std::array<std::uint8_t, 3> color{255, 48, 0};  // RGB of the edges
  int thicknessPx = 1;                            // line width, pixels
};

// Draws every face edge of `mesh` (as posed) through P over `image` (anti-aliased lines).
// Edges with an end behind the camera are left out.
void drawWireframe(RgbImage& image, const Mesh& mesh, const ProjectionMatrix& P, const WireframeStyle& style = {});

// The implicit two-view camera of a tracking rig that films the tank from the side and, through
// a mirror under it, from below, both into one video frame. Each view is orthographic (the tank
// is far from the camera compared with its depth): no calibration matrix, only a scale and the
// pixel where the world origin falls. Side view: the camera on the fish's left looking along
// +y, image columns along +x, rows along −z (dorsal up). Bottom view, as seen from below
// looking along +z: columns along +x, rows along +y.
struct OrthographicView {
  double pxPerMm = 1.0;                           // image scale of this view, > 0
  Eigen::Vector2d originPx = Eigen::Vector2d::Zero();  // pixel (column, row) of the world origin
};
struct TwoViewCamera {
  OrthographicView side;    // the x–z view
  OrthographicView bottom;  // the x–y view
};
// Each view as an affine 3×4 matrix (last row 0 0 0 1, so w = 1 for every point): what
// projectPoint and drawWireframe take.
ProjectionMatrix sideViewMatrix(const TwoViewCamera& camera);
ProjectionMatrix bottomViewMatrix(const TwoViewCamera& camera);
// Draws the posed wireframe in both views.
void drawWireframe(RgbImage& image, const Mesh& mesh, const TwoViewCamera& camera, const WireframeStyle& style = {});

// PNG files (8-bit; grey or RGB read as RGB). Io errors name the path.
RgbImage readPng(const std::filesystem::path& path);
void writePng(const RgbImage& image, const std::filesystem::path& path);

}  // namespace bodymodel::tracking
