#include "bodymodel/simulate/photo_render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/random.hpp"
#include "fish_appearance.hpp"

namespace bodymodel {
namespace {
constexpr int kShiftBits = 4;  // sub-pixel precision of the drawing calls (1/16 super-pixel)

Eigen::Matrix3d toEigen(const cv::Mat& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m.at<double>(r, c);
  return out / out(2, 2);
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void validate(const PhotoRenderOptions& o) {
  const bool ok = o.pxPerMm > 0.0 && o.gridMm > 0.0 && o.gridLineMm > 0.0 && o.gridWidthMm > 0.0 && o.gridHeightMm > 0.0 &&
                  o.supersample >= 1 && o.supersample <= 8 && std::abs(o.radialK1) < 0.2 && o.edgeOpacity > 0.0 &&
                  o.edgeOpacity <= 1.0 && o.edgeRampMm > 0.0 && o.shadowStrength >= 0.0 && o.shadowStrength < 1.0 &&
                  o.palePatches >= 0 && std::abs(o.cameraRollDeg) <= 45.0 && o.blurSigmaPx >= 0.0 && o.noiseSigma >= 0.0 && o.shotNoise >= 0.0;
  if (!ok)
    throwInputError({}, "photo options: scale, grid, line width and edge ramp must be positive, supersample 1..8, "
                        "|k1| < 0.2, |camera roll| <= 45 degrees, edge opacity in (0, 1], shadow strength in [0, 1), "
                        "no negative noise or blur");
  if (o.bitDepth != 8 && o.bitDepth != 16) throwInputError({}, "photo options: bit depth must be 8 or 16");
  if (!(o.cameraHeightMm >= 0.0) || !(o.liftMm >= 0.0))
    throwInputError({}, "photo options: the camera height (0: no parallax) and the fish's lift must not be negative");
}

// The outline's height above the grid along the body, tabulated every kTableStepMm for the
// per-pixel lookups (the outline itself uses the exact values).
constexpr double kTableStepMm = 0.25;
struct AlongBody {
  std::vector<double> values;
  double at(double x) const {
    const double t = std::clamp(x / kTableStepMm, 0.0, static_cast<double>(values.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(t), values.size() - 2);
    return values[i] + (t - i) * (values[i + 1] - values[i]);
  }
};
template <class F>
AlongBody tabulate(const ParametricBody& body, F f) {
  AlongBody table;
  const int n = static_cast<int>(std::ceil(body.length() / kTableStepMm)) + 1;
  for (int i = 0; i < n; ++i) table.values.push_back(f(std::min(i * kTableStepMm, body.length())));
  return table;
}

// Per-channel tints of paper, grid lines and fish (grey: all 1).
struct Tints {
  std::array<double, 3> paper{1, 1, 1}, line{1, 1, 1}, fish{1, 1, 1};
};
Tints tints(bool colour) {
  if (!colour) return {};
  return {{1.0, 0.97, 0.90}, {0.80, 0.90, 1.15}, {1.12, 0.96, 0.80}};
}
}  // namespace

Eigen::Vector2d applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

void fitGridToBody(PhotoRenderOptions& o, const BodyParameters& body) {
  const auto steps = [&](double mm) { return std::ceil(mm / o.gridMm - 1e-9) * o.gridMm; };
  o.gridWidthMm = std::max(o.gridWidthMm, steps(body.lengthMm + 30.0));
  o.gridHeightMm = std::max(o.gridHeightMm, steps(body.maxHeightMm + 30.0));
}

Eigen::Vector2d LateralPhoto::bodyToImage(const Eigen::Vector2d& body) const {
  return lens.distort(applyHomography(bodyToPixel, body));
}
Eigen::Vector2d LateralPhoto::gridToImage(const Eigen::Vector2d& grid) const {
  return lens.distort(applyHomography(gridToPixel, grid));
}
double LateralPhoto::grey(int column, int row) const {
  const std::size_t at = (static_cast<std::size_t>(row) * width + column) * channels;
  double sum = 0.0;
  for (int k = 0; k < channels; ++k) sum += samples[at + k];
  return sum / channels / (bitDepth == 16 ? 65535.0 : 255.0);
}

double largestHalfWidthMm(const ParametricBody& body) {
  double largest = 0.0;
  for (double x = 0.0; x <= body.length(); x += 0.25) largest = std::max(largest, body.widestPoint(x).halfWidth);
  return largest;
}

OutlineHeight::OutlineHeight(const ParametricBody& body, PhotoView view, double liftMm)
    : body_(body), view_(view), liftMm_(liftMm) {
  if (view_ == PhotoView::Lateral) {
    restingHalfWidthMm_ = largestHalfWidthMm(body);
    max_ = liftMm_ + restingHalfWidthMm_;
  } else {
    for (double x = 0.0; x <= body.length(); x += 0.25) max_ = std::max(max_, atMm(x));
  }
}

double OutlineHeight::atMm(double x) const {
  if (view_ == PhotoView::Lateral) return liftMm_ + restingHalfWidthMm_;
  const ParametricBody::Widest widest = body_.widestPoint(x);
  return liftMm_ + std::max(0.0, widest.z - body_.ventralZ(x));
}

namespace {
LateralPhoto renderView(const ParametricBody& body, PhotoView view, const PhotoRenderOptions& o) {
  validate(o);
  SimRandom rng(mixSeed(o.seed, 7001));
  const bool lateral = view == PhotoView::Lateral;
  const std::vector<Eigen::Vector2d> outline = lateral ? body.lateralOutline() : body.dorsalOutline();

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
  const double roll = o.cameraRollDeg * std::numbers::pi / 180.0;
  const cv::Point2f imageCentre(static_cast<float>(0.5 * (width - 1)), static_cast<float>(0.5 * (height - 1)));
  for (int i = 0; i < 4; ++i) {
    const cv::Point2f d = nominal(gridCorners[i].x, gridCorners[i].y) - imageCentre;
    pixelCorners[i] = imageCentre + cv::Point2f(static_cast<float>(std::cos(roll) * d.x - std::sin(roll) * d.y),
                                                static_cast<float>(std::sin(roll) * d.x + std::cos(roll) * d.y));
    pixelCorners[i].x += static_cast<float>(rng.uniform(-jitter, jitter));
    pixelCorners[i].y += static_cast<float>(rng.uniform(-jitter, jitter));
  }
  LateralPhoto photo;
  photo.view = view;
  photo.width = width;
  photo.height = height;
  photo.channels = o.colour ? 3 : 1;
  photo.bitDepth = o.bitDepth;
  photo.bodyToGrid = bodyToGrid;
  photo.gridToPixel = toEigen(cv::getPerspectiveTransform(gridCorners, pixelCorners));
  photo.bodyToPixel = photo.gridToPixel * photo.bodyToGrid;
  photo.lens = RadialDistortion::centred(o.radialK1, width, height);
  photo.outlinePx.reserve(outline.size());
  // Parallax: the outline at height d above the grid is seen at c + (g − c)·D/(D − d) on it.
  const double cameraHeight = o.cameraHeightMm;
  photo.cameraHeightMm = cameraHeight;
  photo.liftMm = o.liftMm;
  photo.nadirGridMm = applyHomography(photo.gridToPixel.inverse(), photo.lens.centre);
  const Eigen::Vector2d nadir = photo.nadirGridMm;
  const OutlineHeight outlineHeight(body, view, o.liftMm);
  const AlongBody heightAbove = tabulate(body, [&](double x) { return outlineHeight.atMm(x); });
  if (cameraHeight > 0.0 && !(cameraHeight > 2.0 * outlineHeight.maxMm()))
    throwInputError({}, "photo options: the camera must be more than twice the fish's height above the grid");
  for (const auto& p : outline) {
    if (cameraHeight > 0.0) {
      const Eigen::Vector2d g = applyHomography(bodyToGrid, p);
      const double d = outlineHeight.atMm(p.x());
      photo.outlinePx.push_back(photo.gridToImage(nadir + (g - nadir) * (cameraHeight / (cameraHeight - d))));
    } else {
      photo.outlinePx.push_back(photo.bodyToImage(p));
    }
  }

  // Coverage of the fish and of the grid lines, drawn supersampled, then area-averaged.
  const int S = o.supersample;
  auto toSuper = [&](const Eigen::Vector2d& pixel) {  // pixel centres stay centred in their S×S block
    const double fixedPoint = 1 << kShiftBits;
    return cv::Point(static_cast<int>(std::lround((S * (pixel.x() + 0.5) - 0.5) * fixedPoint)),
                     static_cast<int>(std::lround((S * (pixel.y() + 0.5) - 0.5) * fixedPoint)));
  };
  auto coverage = [&](const cv::Mat& super) {
    cv::Mat out;
    cv::resize(super, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    out.convertTo(out, CV_64F, 1.0 / 255.0);
    return out;
  };
  cv::Mat lineSuper(height * S, width * S, CV_8UC1, cv::Scalar(0));
  const int lineThickness = std::max(1, static_cast<int>(std::lround(o.gridLineMm * o.pxPerMm * S)));
  auto gridLine = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {  // a polyline: the lens bends it
    const int steps = std::max(2, static_cast<int>(std::ceil((b - a).norm() / 1.0)));
    std::vector<cv::Point> points;
    for (int i = 0; i <= steps; ++i) points.push_back(toSuper(photo.gridToImage(a + (b - a) * (double(i) / steps))));
    cv::polylines(lineSuper, points, false, cv::Scalar(255), lineThickness, cv::LINE_8, kShiftBits);
  };
  for (double gx = 0.0; gx <= o.gridWidthMm + 1e-9; gx += o.gridMm) gridLine({gx, 0.0}, {gx, o.gridHeightMm});
  for (double gz = 0.0; gz <= o.gridHeightMm + 1e-9; gz += o.gridMm) gridLine({0.0, gz}, {o.gridWidthMm, gz});
  const cv::Mat lines = coverage(lineSuper);
  lineSuper.release();
  cv::Mat fishSuper(height * S, width * S, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> polygon;
  for (const auto& p : photo.outlinePx) polygon.push_back(toSuper(p));
  const cv::Point* polygons[1] = {polygon.data()};
  const int counts[1] = {static_cast<int>(polygon.size())};
  cv::fillPoly(fishSuper, polygons, counts, 1, cv::Scalar(255), cv::LINE_8, kShiftBits);
  const cv::Mat fish = coverage(fishSuper);
  fishSuper.release();

  // The shadow (the fish shifted down-right, soft) and the rim's opacity ramp.
  const double shadowPx = o.shadowOffsetMm * o.pxPerMm;
  cv::Mat shadow;
  const cv::Mat shiftBy = (cv::Mat_<double>(2, 3) << 1, 0, 0.6 * shadowPx, 0, 1, 0.8 * shadowPx);
  cv::warpAffine(fish, shadow, shiftBy, fish.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (shadowPx > 0.0) cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), 0.7 * shadowPx);
  cv::Mat inside, depthPx;
  cv::compare(fish, 0.5, inside, cv::CMP_GT);
  cv::distanceTransform(inside, depthPx, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);

  // Reflectance per channel: paper and lines, shadowed, under the fish with its rim's opacity.
  const Tints tint = tints(o.colour);
  const detail::FishAppearance look(body, o, mixSeed(o.seed, 7003));
  const Eigen::Matrix3d pixelToBody = photo.bodyToPixel.inverse();
  const Eigen::Matrix3d pixelToGrid = photo.gridToPixel.inverse(), gridToBody = photo.bodyToGrid.inverse();
  const AlongBody halfWidth = lateral ? AlongBody{} : tabulate(body, [&](double x) { return body.widestPoint(x).halfWidth; });
  // The body point seen at an ideal pixel: with parallax, undo the magnification at the
  // point's own height (three fixed-point steps: the height changes slowly along the body).
  const auto seenBodyPoint = [&](const Eigen::Vector2d& ideal) {
    Eigen::Vector2d b = applyHomography(pixelToBody, ideal);
    if (cameraHeight > 0.0) {
      const Eigen::Vector2d seen = applyHomography(pixelToGrid, ideal);
      for (int i = 0; i < 3; ++i)
        b = applyHomography(gridToBody, nadir + (seen - nadir) * ((cameraHeight - heightAbove.at(b.x())) / cameraHeight));
    }
    return b;
  };
  // Where on the lateral pattern a point lies: the dorsal view shows the back along its
  // midline (height fraction 1) and the flanks toward its edges (down to the middle, ½).
  const auto patternPoint = [&](const Eigen::Vector2d& b) {
    if (lateral) return b;
    const double w = 1.0 - 0.5 * std::min(1.0, std::abs(b.y()) / std::max(halfWidth.at(b.x()), 1e-6));
    return Eigen::Vector2d(b.x(), body.ventralZ(b.x()) + w * body.height(b.x()));
  };
  const int C = photo.channels;
  cv::Mat image(height, width, C == 3 ? CV_64FC3 : CV_64FC1);
  const double rampPx = o.edgeRampMm * o.pxPerMm;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double lineCover = lines.at<double>(r, c), fishCover = fish.at<double>(r, c);
      const double shade = 1.0 - o.shadowStrength * shadow.at<double>(r, c);
      double fishLevel = 0.0, glint = 0.0, alpha = 0.0;
      if (fishCover > 0.0) {
        const Eigen::Vector2d b = patternPoint(seenBodyPoint(photo.lens.undistort(Eigen::Vector2d(c, r))));
        fishLevel = look.level(b.x(), b.y());
        glint = look.highlight(b.x(), b.y());
        alpha = fishCover * (o.edgeOpacity + (1.0 - o.edgeOpacity) * smoothstep(depthPx.at<float>(r, c) / rampPx));
      }
      double* out = image.ptr<double>(r) + static_cast<std::ptrdiff_t>(c) * C;
      for (int k = 0; k < C; ++k) {
        const double ground = shade * (o.paperLevel * tint.paper[k] * (1.0 - lineCover) + o.gridLevel * tint.line[k] * lineCover);
        const double animal = fishLevel * (tint.fish[k] * (1.0 - glint) + glint);
        out[k] = alpha * animal + (1.0 - alpha) * ground;
      }
    }
  }

  // Camera: blur, uneven light, noise, quantization.
  if (o.blurSigmaPx > 0.0) cv::GaussianBlur(image, image, cv::Size(0, 0), o.blurSigmaPx, o.blurSigmaPx, cv::BORDER_REPLICATE);
  const double lightAngle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const Eigen::Vector2d lightDir(std::cos(lightAngle), std::sin(lightAngle));
  const Eigen::Vector2d hotSpot(rng.uniform(0.3, 0.7) * width, rng.uniform(0.3, 0.7) * height);
  const double diagonal = std::hypot(width, height);
  const double fullScale = o.bitDepth == 16 ? 65535.0 : 255.0, perLevel = fullScale / 255.0;
  SimRandom noise(mixSeed(o.seed, 7002));
  photo.samples.resize(static_cast<std::size_t>(width) * height * C);
  for (int r = 0; r < height; ++r) {
    const double* in = image.ptr<double>(r);
    for (int c = 0; c < width; ++c) {
      const Eigen::Vector2d q(c, r);
      const double gradient = 0.5 + lightDir.dot(q - Eigen::Vector2d(0.5 * width, 0.5 * height)) / diagonal;
      const double vignette = std::min(1.0, (q - hotSpot).squaredNorm() / (0.25 * diagonal * diagonal));
      const double light = 1.0 - o.lightFalloff * (0.5 * gradient + 0.5 * vignette);
      for (int k = 0; k < C; ++k) {
        const double level = in[static_cast<std::ptrdiff_t>(c) * C + k] * light;
        const double sigma = std::sqrt(o.noiseSigma * o.noiseSigma + o.shotNoise * std::max(0.0, level));
        const double value = (level + sigma * noise.normal()) * perLevel;
        photo.samples[(static_cast<std::size_t>(r) * width + c) * C + k] =
            static_cast<std::uint16_t>(std::clamp(std::lround(value), 0L, static_cast<long>(fullScale)));
      }
    }
  }
  return photo;
}
}  // namespace

LateralPhoto renderLateralPhoto(const ParametricBody& body, const PhotoRenderOptions& o) {
  return renderView(body, PhotoView::Lateral, o);
}

LateralPhoto renderDorsalPhoto(const ParametricBody& body, const PhotoRenderOptions& o) {
  return renderView(body, PhotoView::Dorsal, o);
}

}  // namespace bodymodel
