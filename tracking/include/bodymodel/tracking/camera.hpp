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

// PNG files (8-bit; grey or RGB read as RGB). Io errors name the path.
RgbImage readPng(const std::filesystem::path& path);
void writePng(const RgbImage& image, const std::filesystem::path& path);

}  // namespace bodymodel::tracking
