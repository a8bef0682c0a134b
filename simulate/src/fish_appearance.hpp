#pragma once
// What the fish looks like on the photo: its reflectance at a body-frame point (x, z) mm of
// the lateral silhouette, from the body's own profile (the height fraction w between the
// ventral and dorsal edges) and a seeded pattern. Private to the photo renderer.
#include <cstdint>
#include <vector>

#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/photo_render.hpp"

namespace bodymodel::detail {

class FishAppearance {
 public:
  FishAppearance(const ParametricBody& body, const PhotoRenderOptions& options, std::uint64_t seed);
  // Grey level 0..255 (reflectance under the reference light) at body (x, z).
  double level(double x, double z) const;
  // How much of it is a specular highlight (0..1): the colour renderer keeps highlights white.
  double highlight(double x, double z) const;

 private:
  struct Patch {
    double x, w, lengthMm, heightFraction, strength;
  };
  struct Wave {
    double kx, kz, phase, amplitude;
  };
  const ParametricBody& body_;
  const PhotoRenderOptions& o_;
  std::vector<Patch> patches_;
  std::vector<Wave> mottling_;
  double eyeX_ = 0.0, eyeW_ = 0.0, eyeRadiusMm_ = 1.5;
  std::vector<double> glintX_;  // centres of the highlights along the back
};

}  // namespace bodymodel::detail
