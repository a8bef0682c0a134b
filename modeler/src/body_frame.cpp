#include "bodymodel/body_frame.hpp"

#include <algorithm>

#include "bodymodel/error.hpp"

namespace bodymodel {

BodyFrameFit findBodyFrame(const std::vector<Point3>& dorsal, const std::vector<Point3>& ventral,
                           SnoutEnd snout) {
  BodyFrameFit fit;
  std::vector<Point3> d = dorsal, v = ventral;
  // Make the ventral rail run the same way as the dorsal one.
  const double same = (d.front() - v.front()).norm() + (d.back() - v.back()).norm();
  const double crossed = (d.front() - v.back()).norm() + (d.back() - v.front()).norm();
  if (crossed < same) {
    std::reverse(v.begin(), v.end());
    fit.reverseVentral = true;
  }
  // Height profile along the body; a fish is tallest nearer its head.
  constexpr int kSamples = 64;
  std::vector<double> height(kSamples + 1);
  Point3 dorsalDirection = Point3::Zero();
  for (int k = 0; k <= kSamples; ++k) {
    const Point3 diff = pointAtArcFraction(d, double(k) / kSamples) - pointAtArcFraction(v, double(k) / kSamples);
    height[k] = diff.norm();
    dorsalDirection += diff;
  }
  bool snoutAtStart = true;
  if (snout == SnoutEnd::RailEnd) {
    snoutAtStart = false;
  } else if (snout == SnoutEnd::Auto) {
    const auto tallest = std::max_element(height.begin(), height.end()) - height.begin();
    snoutAtStart = tallest <= kSamples / 2;
  }
  if (!snoutAtStart) {
    std::reverse(d.begin(), d.end());
    std::reverse(v.begin(), v.end());
    fit.reverseDorsal = true;
    fit.reverseVentral = !fit.reverseVentral;
  }
  const Point3 snoutTip = 0.5 * (d.front() + v.front());
  const Point3 tailTip = 0.5 * (d.back() + v.back());
  fit.snoutGapMm = (d.front() - v.front()).norm();
  fit.tailGapMm = (d.back() - v.back()).norm();
  fit.lengthMm = (tailTip - snoutTip).norm();
  if (fit.lengthMm < 1e-6) throwGeometryError("the rails' snout and tail ends coincide; cannot find the body axis");
  const Point3 x = (tailTip - snoutTip) / fit.lengthMm;
  Point3 z = dorsalDirection - dorsalDirection.dot(x) * x;
  if (z.norm() < 1e-9 * kSamples) throwGeometryError("the dorsal and ventral rails coincide; cannot find the dorsal direction");
  z.normalize();
  const Point3 y = z.cross(x);
  Eigen::Matrix3d bodyAxesInDigitizer;
  bodyAxesInDigitizer << x, y, z;
  fit.digitizerToBody.linear() = bodyAxesInDigitizer.transpose();
  fit.digitizerToBody.translation() = -(bodyAxesInDigitizer.transpose() * snoutTip);
  return fit;
}

}  // namespace bodymodel
