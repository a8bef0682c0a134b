#include "fish_appearance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodymodel/simulate/random.hpp"

namespace bodymodel::detail {
namespace {
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
}  // namespace

FishAppearance::FishAppearance(const ParametricBody& body, const PhotoRenderOptions& options, std::uint64_t seed)
    : body_(body), o_(options) {
  SimRandom rng(seed);
  const double length = body.length();
  for (int i = 0; i < options.palePatches; ++i)
    patches_.push_back({rng.uniform(0.12, 0.9) * length, rng.uniform(0.15, 0.85), rng.uniform(5.0, 14.0),
                        rng.uniform(0.25, 0.5), rng.uniform(0.6, 1.0)});
  for (int i = 0; i < 6; ++i) {
    const double wavelength = rng.uniform(2.5, 9.0), angle = rng.uniform(0.0, std::numbers::pi);
    mottling_.push_back({2.0 * std::numbers::pi / wavelength * std::cos(angle), 2.0 * std::numbers::pi / wavelength * std::sin(angle),
                         rng.uniform(0.0, 2.0 * std::numbers::pi), rng.uniform(2.0, 4.0)});
  }
  eyeX_ = rng.uniform(0.04, 0.05) * length;
  eyeW_ = rng.uniform(0.58, 0.66);
  for (int i = 0; i < 4; ++i) glintX_.push_back(rng.uniform(0.15, 0.6) * length);
}

double FishAppearance::highlight(double x, double z) const {
  const double h = body_.height(x);
  if (!(h > 1e-6)) return 0.0;
  const double w = (z - body_.ventralZ(x)) / h;
  double glint = 0.0;
  // Catch-light in the eye, and wet highlights along the upper flank.
  const double eyeZ = body_.ventralZ(eyeX_) + eyeW_ * body_.height(eyeX_);
  const double de = std::hypot(x - (eyeX_ - 0.35 * eyeRadiusMm_), z - (eyeZ + 0.35 * eyeRadiusMm_));
  glint = std::max(glint, 1.0 - smoothstep((de - 0.25) / 0.15));
  for (double gx : glintX_) {
    const double along = (x - gx) / 3.5, across = (w - 0.78) * h / 0.6;
    glint = std::max(glint, 0.85 * std::exp(-0.5 * (along * along + across * across)));
  }
  return glint;
}

double FishAppearance::level(double x, double z) const {
  const double h = body_.height(x);
  if (!(h > 1e-6)) return o_.bellyLevel;
  const double w = std::clamp((z - body_.ventralZ(x)) / h, 0.0, 1.0);
  // Counter-shading: dark back, lighter belly; the rims darker where the body turns away.
  double level = o_.bellyLevel + (o_.backLevel - o_.bellyLevel) * smoothstep(1.2 * w - 0.1);
  level *= 0.8 + 0.2 * std::sqrt(std::max(0.0, std::sin(std::numbers::pi * w)));
  for (const Wave& m : mottling_) level += m.amplitude * std::sin(m.kx * x + m.kz * z + m.phase);
  for (const Patch& p : patches_) {
    const double u = (x - p.x) / (0.5 * p.lengthMm), v = (w - p.w) / (0.5 * p.heightFraction);
    const double weight = p.strength * (1.0 - smoothstep(std::sqrt(u * u + v * v) - 0.3));
    level += weight * (o_.paleLevel - level);
  }
  // The eye: a grey iris ring around a black pupil.
  const double eyeZ = body_.ventralZ(eyeX_) + eyeW_ * body_.height(eyeX_);
  const double de = std::hypot(x - eyeX_, z - eyeZ);
  if (de < eyeRadiusMm_ + 0.2) {
    const double iris = 1.0 - smoothstep((de - eyeRadiusMm_) / 0.2);
    level += iris * (110.0 - level);
    level += (1.0 - smoothstep((de - 0.55 * eyeRadiusMm_) / 0.15)) * (12.0 - level);
  }
  const double glint = highlight(x, z);
  return level + glint * (250.0 - level);
}

}  // namespace bodymodel::detail
