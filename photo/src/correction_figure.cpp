#include "bodymodel/photo/correction_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/photo/codecs.hpp"

namespace bodymodel::photo {
namespace {
constexpr int kShiftBits = 4;  // sub-pixel precision of the drawing calls
constexpr double kDimOffset = 30.0, kDimGain = 0.55;  // the photo shown at 30 + 0.55 × its level: at most 170
constexpr int kLegendRowPx = 22;

cv::Scalar colour(const unsigned char (&bgr)[3]) { return {double(bgr[0]), double(bgr[1]), double(bgr[2])}; }

// A photo point in figure coordinates (fixed point), pixel centres kept centred.
cv::Point toFigure(const Eigen::Vector2d& px, double scale) {
  const double f = 1 << kShiftBits;
  return {static_cast<int>(std::lround(((px.x() + 0.5) * scale - 0.5) * f)), static_cast<int>(std::lround(((px.y() + 0.5) * scale - 0.5) * f))};
}

void drawClosed(cv::Mat& figure, const std::vector<cv::Point>& points, const unsigned char (&bgr)[3], int thickness) {
  if (points.size() < 2) return;
  cv::polylines(figure, points, true, colour(bgr), thickness, cv::LINE_8, kShiftBits);
}

// The largest round length (1, 2, 5 × 10^k mm) that is at most `limitPx` long.
double scaleBarMm(double figurePxPerMm, double limitPx) {
  double best = 1.0;
  for (double decade = 0.1; decade <= 10000.0; decade *= 10.0)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade * figurePxPerMm <= limitPx) best = m * decade;
  return best;
}
}  // namespace

CorrectionFigure renderCorrectionFigure(const Image& photo, const GridCalibration& calibration, const std::vector<Eigen::Vector2d>& silhouettePx,
                                        const std::vector<Eigen::Vector2d>& beforeMm, const std::vector<Eigen::Vector2d>& afterMm,
                                        const CorrectionFigureOptions& o) {
  if (photo.width <= 0 || photo.height <= 0 || photo.grey.size() != static_cast<std::size_t>(photo.width) * photo.height)
    throwInputError({photo.source, 0, 0}, "correction figure: the photo has no pixels");
  if (o.maxWidthPx < 64 || !(o.residualMagnification > 0.0) || o.lineThicknessPx < 1 || o.lineThicknessPx > 10)
    throwInputError({photo.source, 0, 0}, "correction figure options: width at least 64 px, magnification > 0, line thickness 1..10 px");

  // The photo, downscaled by area averaging, dimmed and grey in all three channels.
  const double scale = std::min(1.0, double(o.maxWidthPx) / photo.width);
  const int width = std::max(1, static_cast<int>(std::lround(photo.width * scale)));
  const int photoHeight = std::max(1, static_cast<int>(std::lround(photo.height * scale)));
  const cv::Mat grey(photo.height, photo.width, CV_32FC1, const_cast<float*>(photo.grey.data()));
  cv::Mat small;
  cv::resize(grey, small, cv::Size(width, photoHeight), 0, 0, cv::INTER_AREA);
  cv::Mat dimmed;
  small.convertTo(dimmed, CV_8UC1, kDimGain * 255.0, kDimOffset);
  const int legendRows = 5;
  const int height = photoHeight + legendRows * kLegendRowPx + 12;
  cv::Mat figure(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::cvtColor(dimmed, figure(cv::Rect(0, 0, width, photoHeight)), cv::COLOR_GRAY2BGR);

  // Outlines: the silhouette (photo pixels), then the model before and after (grid mm).
  const auto pixels = [&](const std::vector<Eigen::Vector2d>& px) {
    std::vector<cv::Point> out;
    out.reserve(px.size());
    for (const auto& p : px) out.push_back(toFigure(p, scale));
    return out;
  };
  const auto fromGrid = [&](const std::vector<Eigen::Vector2d>& mm) {
    std::vector<Eigen::Vector2d> px;
    px.reserve(mm.size());
    for (const auto& g : mm) px.push_back(calibration.gridToImage(g));
    return pixels(px);
  };
  cv::Mat panel = figure(cv::Rect(0, 0, width, photoHeight));
  const int thick = o.lineThicknessPx;
  // The silhouette wider, so that it shows either side of an outline that lies on it.
  drawClosed(panel, pixels(silhouettePx), CorrectionFigureColours::silhouette, thick + 2);
  drawClosed(panel, fromGrid(beforeMm), CorrectionFigureColours::before, thick);
  drawClosed(panel, fromGrid(afterMm), CorrectionFigureColours::after, thick);

  // Residual vectors from each intersection, magnified; the worst of those used, for the legend.
  double worstUsed = 0.0;
  int used = 0;
  for (const GridIntersection& g : calibration.intersections) {
    const cv::Point from = toFigure(g.imagePx, scale);
    const cv::Point to = toFigure(g.imagePx + o.residualMagnification * g.residualPx, scale);
    const auto& c = g.used ? CorrectionFigureColours::residual : CorrectionFigureColours::outlier;
    cv::line(panel, from, to, colour(c), thick, cv::LINE_8, kShiftBits);
    cv::circle(panel, from, (thick + 1) << kShiftBits, colour(c), cv::FILLED, cv::LINE_8, kShiftBits);
    if (g.used) worstUsed = std::max(worstUsed, g.residualPx.norm()), ++used;
  }

  // Legend strip: a swatch and a line of text per mark, the scale bar at the right.
  const cv::Scalar text(235, 235, 235);
  const auto row = [&](int k, const unsigned char (&bgr)[3], const std::string& words) {
    const int y = photoHeight + 6 + k * kLegendRowPx + kLegendRowPx / 2;
    cv::line(figure, {10, y}, {40, y}, colour(bgr), 3, cv::LINE_8);
    cv::putText(figure, words, {50, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, text, 1, cv::LINE_8);
  };
  row(0, CorrectionFigureColours::silhouette, "fish silhouette found on the photo");
  row(1, CorrectionFigureColours::before, "model outline before the correction");
  row(2, CorrectionFigureColours::after, "model outline after the correction");
  row(3, CorrectionFigureColours::residual,
      fmt::format("grid residuals x{:g} ({} of {} intersections used, RMS {:.3f} px, max {:.3f} px)", o.residualMagnification, used,
                  calibration.intersections.size(), calibration.rmsPx, worstUsed));
  row(4, CorrectionFigureColours::outlier, "intersections the fit left out");
  const double figurePxPerMm = calibration.pxPerMm * scale;
  if (figurePxPerMm > 0.0) {
    const double barMm = scaleBarMm(figurePxPerMm, 0.2 * width);
    const int barPx = std::max(1, static_cast<int>(std::lround(barMm * figurePxPerMm)));
    const int x1 = width - 20, x0 = x1 - barPx, y = photoHeight + 6 + kLegendRowPx;
    cv::rectangle(figure, {x0, y - 3}, {x1, y + 3}, text, cv::FILLED, cv::LINE_8);
    cv::putText(figure, fmt::format("{:g} mm", barMm), {x0, y + 24}, cv::FONT_HERSHEY_SIMPLEX, 0.45, text, 1, cv::LINE_8);
  }

  cv::cvtColor(figure, figure, cv::COLOR_BGR2RGB);  // drawn in OpenCV's B, G, R order
  CorrectionFigure out;
  PngOptions png;  // fast: the figure is made in every build with a photo (33 against 180 ms, 0.50 against 0.38 MB)
  png.level = 1;
  png.paethOnly = true;
  out.png = encodePng(figure, png);
  out.width = width;
  out.height = height;
  out.photoHeight = photoHeight;
  out.scale = scale;
  return out;
}

}  // namespace bodymodel::photo
