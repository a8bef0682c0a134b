#include "bodymodel/photo/parallax.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bodymodel/error.hpp"

namespace bodymodel::photo {
namespace {
[[noreturn]] void fail(const GridCalibration& c, const std::string& what) { throwInputError({c.source, 0, 0}, "parallax correction: " + what); }

void validate(const GridCalibration& c, const WidthProfile& w, const ParallaxOptions& o) {
  if (!(o.cameraHeightMm > 0.0)) fail(c, fmt::format("the camera height must be positive (got {:g} mm)", o.cameraHeightMm));
  if (!(o.liftMm >= 0.0)) fail(c, fmt::format("the fish's lift above the grid must not be negative (got {:g} mm)", o.liftMm));
  if (w.alongMm.size() < 2 || w.alongMm.size() != w.halfWidthMm.size())
    fail(c, fmt::format("the width profile needs at least two stations with one width each (got {} and {})", w.alongMm.size(),
                        w.halfWidthMm.size()));
  if (!((w.tailMm - w.snoutMm).norm() > 0.0)) fail(c, "the width profile's snout and tail are the same point");
  for (std::size_t i = 0; i < w.alongMm.size(); ++i) {
    if (!(w.halfWidthMm[i] >= 0.0)) fail(c, fmt::format("the width profile has a negative width at {:g} mm", w.alongMm[i]));
    if (i > 0 && !(w.alongMm[i] > w.alongMm[i - 1])) fail(c, "the width profile's stations must increase from the snout");
  }
  const double highest = o.liftMm + *std::max_element(w.halfWidthMm.begin(), w.halfWidthMm.end());
  if (!(o.cameraHeightMm > 2.0 * highest))
    fail(c, fmt::format("a camera {:g} mm above the grid is not above twice the outline's height ({:.2f} mm): check photos.camera_height_mm",
                        o.cameraHeightMm, highest));
}

Eigen::Vector2d nadirOf(const GridCalibration& c, const ParallaxOptions& o) { return o.nadirMm ? *o.nadirMm : c.imageToGrid(c.centre); }
}  // namespace

double WidthProfile::at(const Eigen::Vector2d& gridMm) const {
  const Eigen::Vector2d axis = (tailMm - snoutMm).normalized();
  const double s = (gridMm - snoutMm).dot(axis);
  if (s <= alongMm.front()) return halfWidthMm.front();
  if (s >= alongMm.back()) return halfWidthMm.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(alongMm.begin(), alongMm.end(), s) - alongMm.begin());
  const double t = (s - alongMm[i - 1]) / (alongMm[i] - alongMm[i - 1]);
  return halfWidthMm[i - 1] + t * (halfWidthMm[i] - halfWidthMm[i - 1]);
}

std::vector<Eigen::Vector2d> correctParallax(const std::vector<Eigen::Vector2d>& seenMm, const GridCalibration& calibration,
                                             const WidthProfile& profile, const ParallaxOptions& o) {
  validate(calibration, profile, o);
  const Eigen::Vector2d c = nadirOf(calibration, o);
  const double D = o.cameraHeightMm;
  std::vector<Eigen::Vector2d> out;
  out.reserve(seenMm.size());
  for (const auto& seen : seenMm) {
    // The height belongs to the point itself, not to where it is seen: fixed-point steps,
    // each shrinking the error by about the width's slope times |p − c|/D.
    Eigen::Vector2d p = seen;
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector2d next = c + (seen - c) * ((D - (profile.at(p) + o.liftMm)) / D);
      const bool settled = (next - p).norm() < 1e-10;
      p = next;
      if (settled) break;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<Eigen::Vector2d> applyParallax(const std::vector<Eigen::Vector2d>& railPlaneMm, const GridCalibration& calibration,
                                           const WidthProfile& profile, const ParallaxOptions& o) {
  validate(calibration, profile, o);
  const Eigen::Vector2d c = nadirOf(calibration, o);
  const double D = o.cameraHeightMm;
  std::vector<Eigen::Vector2d> out;
  out.reserve(railPlaneMm.size());
  for (const auto& p : railPlaneMm) out.push_back(c + (p - c) * (D / (D - (profile.at(p) + o.liftMm))));
  return out;
}

}  // namespace bodymodel::photo
