#include "bodymodel/tracking/camera.hpp"

#include <png.h>

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <utility>

#include "bodymodel/error.hpp"

namespace bodymodel::tracking {

std::optional<Eigen::Vector2d> projectPoint(const ProjectionMatrix& P, const Eigen::Vector3d& X) {
  const Eigen::Vector3d h = P * X.homogeneous();
  if (!(h.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(h.x() / h.z(), h.y() / h.z());
}

void drawWireframe(RgbImage& image, const Mesh& mesh, const ProjectionMatrix& P, const WireframeStyle& style) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw Error(ErrorKind::Internal, "drawWireframe: the image has no pixels");
  cv::Mat canvas(image.height, image.width, CV_8UC3, image.rgb.data());  // a view: draws into image.rgb
  std::vector<std::optional<Eigen::Vector2d>> pixels;
  pixels.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) pixels.push_back(projectPoint(P, v));
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;  // each shared edge once
  for (const auto& f : mesh.faces) {
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 0; k < corners; ++k) edges.insert(std::minmax(f[k], f[(k + 1) % corners]));
  }
  constexpr int kShift = 4;  // sub-pixel end points: 1/16 pixel
  const auto fixed = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))), static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  const cv::Scalar color(style.color[0], style.color[1], style.color[2]);  // the buffer is RGB
  for (const auto& [a, b] : edges) {
    if (!pixels[a] || !pixels[b]) continue;
    // Far-off points would overflow the fixed-point coordinates; such an edge cannot be seen.
    if (pixels[a]->cwiseAbs().maxCoeff() > 1e6 || pixels[b]->cwiseAbs().maxCoeff() > 1e6) continue;
    cv::line(canvas, fixed(*pixels[a]), fixed(*pixels[b]), color, style.thicknessPx, cv::LINE_AA, kShift);
  }
}

namespace {
ProjectionMatrix orthographic(const OrthographicView& view, const Eigen::Vector3d& columnAxis, const Eigen::Vector3d& rowAxis) {
  if (!(view.pxPerMm > 0.0) || !view.originPx.allFinite())
    throwInputError({}, fmt::format("two-view camera: a view needs a positive scale and a finite origin, found {} px/mm at ({}, {})",
                                    view.pxPerMm, view.originPx.x(), view.originPx.y()));
  ProjectionMatrix p = ProjectionMatrix::Zero();
  p.block<1, 3>(0, 0) = view.pxPerMm * columnAxis.transpose();
  p.block<1, 3>(1, 0) = view.pxPerMm * rowAxis.transpose();
  p(0, 3) = view.originPx.x();
  p(1, 3) = view.originPx.y();
  p(2, 3) = 1.0;
  return p;
}
}  // namespace

ProjectionMatrix sideViewMatrix(const TwoViewCamera& camera) {
  return orthographic(camera.side, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ());
}

ProjectionMatrix bottomViewMatrix(const TwoViewCamera& camera) {
  return orthographic(camera.bottom, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
}

void drawWireframe(RgbImage& image, const Mesh& mesh, const TwoViewCamera& camera, const WireframeStyle& style) {
  drawWireframe(image, mesh, sideViewMatrix(camera), style);
  drawWireframe(image, mesh, bottomViewMatrix(camera), style);
}

RgbImage readPng(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.string().c_str()))
    throwIoError(path.string(), fmt::format("cannot read the image as PNG: {}", png.message));
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throwIoError(path.string(), fmt::format("cannot read the image as PNG: {}", message));
  }
  return image;
}

void writePng(const RgbImage& image, const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.string().c_str(), 0, image.rgb.data(), 0, nullptr))
    throwIoError(path.string(), fmt::format("cannot write the PNG: {}", png.message));
}

}  // namespace bodymodel::tracking
