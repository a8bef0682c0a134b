#include "bodymodel/simulate/photo_render.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <png.h>
#include <zlib.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/simulate/random.hpp"

namespace bodymodel {
namespace {
constexpr int kShiftBits = 4;  // sub-pixel precision of the drawing calls (1/16 super-pixel)

Eigen::Matrix3d toEigen(const cv::Mat& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m.at<double>(r, c);
  return out / out(2, 2);
}
}  // namespace

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

LateralPhoto renderLateralPhoto(const std::vector<Eigen::Vector2d>& outline, const PhotoRenderOptions& o) {
  if (outline.size() < 3) throwGeometryError("the photo silhouette needs at least 3 outline points");
  if (!(o.pxPerMm > 0.0) || !(o.gridMm > 0.0) || o.supersample < 1 || o.supersample > 8 || !(o.gridWidthMm > 0.0) ||
      !(o.gridHeightMm > 0.0))
    throwInputError({}, "photo options: scale, grid and supersampling must be positive (supersample 1..8)");
  SimRandom rng(mixSeed(o.seed, 7001));

  // Body → grid: centre the silhouette's bounding box on the grid, then tilt and shift it.
  Eigen::Vector2d lo = outline.front(), hi = outline.front();
  for (const auto& p : outline) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double tilt = rng.uniform(-o.maxTiltDeg, o.maxTiltDeg) * std::numbers::pi / 180.0;
  const Eigen::Vector2d shift(rng.uniform(-o.maxShiftMm, o.maxShiftMm), rng.uniform(-o.maxShiftMm, o.maxShiftMm));
  const Eigen::Vector2d gridCentre(0.5 * o.gridWidthMm, 0.5 * o.gridHeightMm);
  Eigen::Matrix3d bodyToGrid = Eigen::Matrix3d::Identity();
  bodyToGrid.topLeftCorner<2, 2>() << std::cos(tilt), -std::sin(tilt), std::sin(tilt), std::cos(tilt);
  bodyToGrid.topRightCorner<2, 1>() = gridCentre + shift - bodyToGrid.topLeftCorner<2, 2>() * centre;

  // Grid → pixel: nominal scale with z up, then the four grid corners moved a little (perspective).
  const int width = static_cast<int>(std::lround(o.gridWidthMm * o.pxPerMm + 2 * o.marginPx));
  const int height = static_cast<int>(std::lround(o.gridHeightMm * o.pxPerMm + 2 * o.marginPx));
  auto nominal = [&](double gx, double gz) {
    return cv::Point2f(static_cast<float>(o.marginPx + gx * o.pxPerMm),
                       static_cast<float>(o.marginPx + (o.gridHeightMm - gz) * o.pxPerMm));
  };
  const cv::Point2f gridCorners[4] = {{0.f, 0.f}, {static_cast<float>(o.gridWidthMm), 0.f},
                                      {static_cast<float>(o.gridWidthMm), static_cast<float>(o.gridHeightMm)},
                                      {0.f, static_cast<float>(o.gridHeightMm)}};
  cv::Point2f pixelCorners[4];
  const double jitter = o.perspective * std::min(width, height);
  for (int i = 0; i < 4; ++i) {
    pixelCorners[i] = nominal(gridCorners[i].x, gridCorners[i].y);
    pixelCorners[i].x += static_cast<float>(rng.uniform(-jitter, jitter));
    pixelCorners[i].y += static_cast<float>(rng.uniform(-jitter, jitter));
  }
  LateralPhoto photo;
  photo.width = width;
  photo.height = height;
  photo.bodyToGrid = bodyToGrid;
  photo.gridToPixel = toEigen(cv::getPerspectiveTransform(gridCorners, pixelCorners));
  photo.bodyToPixel = photo.gridToPixel * photo.bodyToGrid;

  // Reflectance, supersampled: paper, grid lines, then the fish on top.
  const int S = o.supersample;
  cv::Mat canvas(height * S, width * S, CV_8UC1, cv::Scalar(o.paperLevel));
  auto toSuper = [&](const Eigen::Vector2d& pixel) {  // pixel centres stay centred in their S×S block
    const double fixedPoint = 1 << kShiftBits;
    return cv::Point(static_cast<int>(std::lround((S * (pixel.x() + 0.5) - 0.5) * fixedPoint)),
                     static_cast<int>(std::lround((S * (pixel.y() + 0.5) - 0.5) * fixedPoint)));
  };
  const int lineThickness = std::max(1, static_cast<int>(std::lround(o.gridLineMm * o.pxPerMm * S)));
  auto gridLine = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    cv::line(canvas, toSuper(applyHomography(photo.gridToPixel, a)), toSuper(applyHomography(photo.gridToPixel, b)),
             cv::Scalar(o.gridLevel), lineThickness, cv::LINE_8, kShiftBits);
  };
  for (double gx = 0.0; gx <= o.gridWidthMm + 1e-9; gx += o.gridMm) gridLine({gx, 0.0}, {gx, o.gridHeightMm});
  for (double gz = 0.0; gz <= o.gridHeightMm + 1e-9; gz += o.gridMm) gridLine({0.0, gz}, {o.gridWidthMm, gz});
  std::vector<cv::Point> polygon;
  polygon.reserve(outline.size());
  for (const auto& p : outline) polygon.push_back(toSuper(applyHomography(photo.bodyToPixel, p)));
  const cv::Point* polygons[1] = {polygon.data()};
  const int counts[1] = {static_cast<int>(polygon.size())};
  cv::fillPoly(canvas, polygons, counts, 1, cv::Scalar(o.fishLevel), cv::LINE_8, kShiftBits);

  // Camera: area-average to pixels, blur, uneven light, noise.
  cv::Mat image;
  cv::resize(canvas, image, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  image.convertTo(image, CV_64F);
  if (o.blurSigmaPx > 0.0) cv::GaussianBlur(image, image, cv::Size(0, 0), o.blurSigmaPx, o.blurSigmaPx, cv::BORDER_REPLICATE);
  const double lightAngle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const Eigen::Vector2d lightDir(std::cos(lightAngle), std::sin(lightAngle));
  const Eigen::Vector2d hotSpot(rng.uniform(0.3, 0.7) * width, rng.uniform(0.3, 0.7) * height);
  const double diagonal = std::hypot(width, height);
  SimRandom noise(mixSeed(o.seed, 7002));
  photo.gray.resize(static_cast<std::size_t>(width) * height);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const Eigen::Vector2d q(c, r);
      const double gradient = 0.5 + lightDir.dot(q - Eigen::Vector2d(0.5 * width, 0.5 * height)) / diagonal;
      const double vignette = std::min(1.0, (q - hotSpot).squaredNorm() / (0.25 * diagonal * diagonal));
      const double light = 1.0 - o.lightFalloff * (0.5 * gradient + 0.5 * vignette);
      const double value = image.at<double>(r, c) * light + o.noiseSigma * noise.normal();
      photo.gray[static_cast<std::size_t>(r) * width + c] =
          static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return photo;
}

// PNG through libpng rather than OpenCV's imgcodecs: imgcodecs brings some 140 shared
// libraries (GDAL among them) that cost every start of the program 60 ms or more. Level 9
// with the RLE strategy, as OpenCV's encoder wrote these photos.
void writePng(const LateralPhoto& photo, const std::filesystem::path& path) {
  if (photo.width <= 0 || photo.height <= 0 || photo.gray.size() != static_cast<std::size_t>(photo.width) * photo.height)
    throwGeometryError("photo has no pixels");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Error(ErrorKind::Internal, "libpng: cannot create a PNG writer");
  }
  std::string bytes;
  const auto append = [](png_structp p, png_bytep data, png_size_t size) {
    static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
  };
  if (setjmp(png_jmpbuf(png))) {  // libpng reports its errors by longjmp
    png_destroy_write_struct(&png, &info);
    throw Error(ErrorKind::Internal, "libpng: cannot encode the photo");
  }
  png_set_write_fn(png, &bytes, append, nullptr);
  png_set_compression_level(png, 9);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(photo.width), static_cast<png_uint_32>(photo.height), 8, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < photo.height; ++r)
    png_write_row(png, photo.gray.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(photo.width));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  writeTextFile(path, bytes);
}

}  // namespace bodymodel
