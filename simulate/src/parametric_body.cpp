#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/parametric_body.hpp"

namespace bodymodel {
namespace {
constexpr double kPi = std::numbers::pi;

// C2 step from 0 to 1 on [0, 1] (first and second derivatives vanish at both ends).
double smootherstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (s * (6.0 * s - 15.0) + 10.0);
}

double mix(double a, double b, double s) { return a + (b - a) * s; }

// Sample-based argmax of f on [lo, hi], refined by golden-section search.
template <class F>
double argmax(F f, double lo, double hi) {
  const int n = 400;
  double best = lo, bestValue = f(lo);
  for (int i = 1; i <= n; ++i) {
    const double t = lo + (hi - lo) * i / n;
    if (const double value = f(t); value > bestValue) best = t, bestValue = value;
  }
  double a = std::max(lo, best - (hi - lo) / n), b = std::min(hi, best + (hi - lo) / n);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 80; ++i) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) > f(d)) b = d; else a = c;
  }
  return 0.5 * (a + b);
}
}  // namespace

BodyParameters albifronsParameters() { return BodyParameters{}; }

ParametricBody::ParametricBody(const BodyParameters& parameters) : p_(parameters) {
  if (!(p_.lengthMm > 0.0) || !(p_.maxHeightMm > 0.0) || !(p_.peakFraction > 0.0 && p_.peakFraction < 0.5) ||
      !(p_.shapeStartMm < p_.shapeEndMm))
    throwGeometryError("impossible body parameters (length, height, peak position or shape span)");
  // Without the tip term the peak of sqrt(t)(1-t)^b sits at t = 1/(1+2b); the tip term and the
  // closure shift it a little, so solve for b (bisection) and H (fixed point) numerically.
  scaleH_ = p_.maxHeightMm / 0.36;
  for (int outer = 0; outer < 6; ++outer) {
    double lo = 0.2, hi = 6.0;
    for (int i = 0; i < 60; ++i) {
      exponentB_ = 0.5 * (lo + hi);
      const double peak = argmax([&](double t) { return rawProfile(t); }, 0.0, 1.0);
      if (peak > p_.peakFraction) lo = exponentB_; else hi = exponentB_;
    }
    const double peak = argmax([&](double t) { return rawProfile(t); }, 0.0, 1.0);
    scaleH_ = p_.maxHeightMm / rawProfile(peak);
  }
}

double ParametricBody::rawProfile(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  const double x = t * p_.lengthMm;
  const double tip = p_.tipHeightMm / scaleH_;
  const double closure = std::sqrt(std::max(0.0, 1.0 - std::exp(-(p_.lengthMm - x) / p_.tipClosureMm)));
  return (std::sqrt(t) * std::pow(1.0 - t, exponentB_) + tip * t) * closure;
}

double ParametricBody::height(double x) const { return scaleH_ * rawProfile(x / p_.lengthMm); }

double ParametricBody::dorsalZ(double x) const {
  const double t = std::clamp(x / p_.lengthMm, 0.0, 1.0);
  return (p_.dorsalFraction0 - p_.dorsalFraction1 * std::sin(kPi * t)) * height(x);
}

double ParametricBody::ventralZ(double x) const { return dorsalZ(x) - height(x); }

SectionShape ParametricBody::shapeAt(double x) const {
  const double s = std::clamp((x - p_.shapeStartMm) / (p_.shapeEndMm - p_.shapeStartMm), 0.0, 1.0);
  // Exponential warp (smooth, monotone, finite slope) then a C2 step: the blend is C2 in x,
  // constant outside the span, and changes fastest near the head.
  const double k = p_.shapeWarp;
  const double warped = k > 1e-9 ? (1.0 - std::exp(-k * s)) / (1.0 - std::exp(-k)) : s;
  const double b = smootherstep(warped);
  return {mix(p_.head.halfWidthRatio, p_.trunk.halfWidthRatio, b), mix(p_.head.keelPower, p_.trunk.keelPower, b),
          mix(p_.head.dorsalPower, p_.trunk.dorsalPower, b), mix(p_.head.roundness, p_.trunk.roundness, b)};
}

Eigen::Vector2d ParametricBody::normalizedSection(double x, double theta) const {
  const SectionShape s = shapeAt(x);
  const double w = 0.5 * (1.0 + std::cos(theta));
  auto fullness = [&](double ww) {
    return std::pow(ww + s.roundness, s.keelPower) * std::pow(1.0 - ww + s.roundness, s.dorsalPower);
  };
  const double amplitude = 2.0 * s.halfWidthRatio / fullness(0.5);  // η(w = ½) = ratio
  return {amplitude * 0.5 * std::sin(theta) * fullness(w), w};
}

Point3 ParametricBody::pointAtX(double x, double theta) const {
  x = std::clamp(x, 0.0, p_.lengthMm);
  const double h = height(x);
  const Eigen::Vector2d n = normalizedSection(x, theta);
  return {x, h * n.x(), ventralZ(x) + h * n.y()};
}

std::vector<Point3> ParametricBody::section(double x, int count) const {
  std::vector<Point3> ring;
  ring.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int j = 0; j < count; ++j) ring.push_back(pointAtX(x, 2.0 * kPi * j / count));
  return ring;
}

double ParametricBody::xAtV(double v) const {
  v = std::clamp(v, 0.0, 1.0);
  return p_.lengthMm * 0.5 * (1.0 - std::cos(kPi * v));
}

double ParametricBody::vAtX(double x) const {
  const double c = std::clamp(1.0 - 2.0 * x / p_.lengthMm, -1.0, 1.0);
  return std::acos(c) / kPi;
}

Point3 ParametricBody::truthPoint(double u, double v) const {
  return pointAtX(xAtV(v), 2.0 * kPi * (u - std::floor(u)));
}

Mesh ParametricBody::mesh(int longitudinal, int around) const {
  if (longitudinal < 2 || around < 3) throwGeometryError("truth mesh needs at least 2 x 3 faces");
  const auto L = static_cast<std::uint32_t>(longitudinal);
  const auto A = static_cast<std::uint32_t>(around);
  Mesh mesh;
  mesh.vertices.reserve((L - 1) * A + 2);
  mesh.vertices.push_back(Point3::Zero());
  for (std::uint32_t i = 1; i < L; ++i)
    for (std::uint32_t j = 0; j < A; ++j)
      mesh.vertices.push_back(truthPoint(static_cast<double>(j) / A, static_cast<double>(i) / L));
  mesh.vertices.push_back(Point3(p_.lengthMm, 0.0, 0.0));
  const std::uint32_t tail = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  auto node = [&](std::uint32_t ring, std::uint32_t j) { return 1 + ring * A + (j % A); };
  mesh.faces.reserve(static_cast<std::size_t>(L) * A);
  for (std::uint32_t j = 0; j < A; ++j) mesh.faces.push_back({0, node(0, j), node(0, j + 1), Mesh::kNone});
  for (std::uint32_t i = 0; i + 2 < L; ++i)
    for (std::uint32_t j = 0; j < A; ++j)
      mesh.faces.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  for (std::uint32_t j = 0; j < A; ++j) mesh.faces.push_back({tail, node(L - 2, j + 1), node(L - 2, j), Mesh::kNone});
  return mesh;
}

ParametricBody::Widest ParametricBody::widestPoint(double x) const {
  if (!(x > 0.0 && x < p_.lengthMm)) return {0.0, x <= 0.0 ? dorsalZ(0.0) : dorsalZ(p_.lengthMm)};
  // η(θ) on (0, π) has one maximum: bracket it on a coarse scan, then golden-section search.
  const auto eta = [&](double theta) { return normalizedSection(x, theta).x(); };
  constexpr int kScan = 64;
  int best = 1;
  for (int k = 2; k < kScan; ++k)
    if (eta(kPi * k / kScan) > eta(kPi * best / kScan)) best = k;
  double a = kPi * (best - 1) / kScan, b = kPi * (best + 1) / kScan;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 60; ++i) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (eta(c) > eta(d))
      b = d;
    else
      a = c;
  }
  const Point3 widest = pointAtX(x, 0.5 * (a + b));
  return {widest.y(), widest.z()};
}

std::vector<Eigen::Vector2d> ParametricBody::dorsalOutline(int samplesPerSide) const {
  const int n = std::max(samplesPerSide, 2);
  std::vector<Eigen::Vector2d> outline;
  outline.reserve(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double x = xAtV(static_cast<double>(i) / (n - 1));
    outline.emplace_back(x, widestPoint(x).halfWidth);
  }
  for (int i = n - 2; i >= 1; --i) {
    const double x = xAtV(static_cast<double>(i) / (n - 1));
    outline.emplace_back(x, -widestPoint(x).halfWidth);
  }
  return outline;
}

std::vector<Eigen::Vector2d> ParametricBody::lateralOutline(int samplesPerRail) const {
  const int n = std::max(samplesPerRail, 2);
  std::vector<Eigen::Vector2d> outline;
  outline.reserve(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double x = xAtV(static_cast<double>(i) / (n - 1));
    outline.emplace_back(x, dorsalZ(x));
  }
  for (int i = n - 2; i >= 1; --i) {
    const double x = xAtV(static_cast<double>(i) / (n - 1));
    outline.emplace_back(x, ventralZ(x));
  }
  return outline;
}

double ParametricBody::distanceTo(const Point3& p) const {
  // Coarse search over (x, θ) near p.x, then Gauss–Newton on |S(x, θ) − p|².
  const double L = p_.lengthMm;
  double bestX = std::clamp(p.x(), 0.0, L), bestT = 0.0;
  double best = (pointAtX(bestX, 0.0) - p).squaredNorm();
  for (int i = -12; i <= 12; ++i) {
    const double x = std::clamp(p.x() + 0.5 * i, 0.0, L);
    for (int j = 0; j < 96; ++j) {
      const double t = 2.0 * kPi * j / 96;
      if (const double d = (pointAtX(x, t) - p).squaredNorm(); d < best) best = d, bestX = x, bestT = t;
    }
  }
  for (int iter = 0; iter < 40; ++iter) {
    const double hx = 1e-6 * std::max(1.0, L), ht = 1e-6;
    const double xa = std::clamp(bestX - hx, 0.0, L), xb = std::clamp(bestX + hx, 0.0, L);
    const Point3 s = pointAtX(bestX, bestT);
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = (pointAtX(xb, bestT) - pointAtX(xa, bestT)) / std::max(xb - xa, 1e-12);
    J.col(1) = (pointAtX(bestX, bestT + ht) - pointAtX(bestX, bestT - ht)) / (2.0 * ht);
    const Eigen::Matrix2d JtJ = J.transpose() * J + 1e-12 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d step = JtJ.ldlt().solve(J.transpose() * (p - s));
    // Damped: halve the step until it does not increase the distance.
    double scale = 1.0;
    bool improved = false;
    for (int k = 0; k < 30 && !improved; ++k, scale *= 0.5) {
      const double x = std::clamp(bestX + scale * step.x(), 0.0, L), t = bestT + scale * step.y();
      if (const double d = (pointAtX(x, t) - p).squaredNorm(); d < best) best = d, bestX = x, bestT = t, improved = true;
    }
    if (!improved || step.norm() < 1e-12) break;
  }
  return std::sqrt(best);
}

}  // namespace bodymodel
