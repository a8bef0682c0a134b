#pragma once
// The ground-truth body of the simulator: an analytic Apteronotus albifrons, 190 mm long, in
// the body frame (origin at the snout tip, +x toward the tail, +z dorsal, +y the fish's right,
// mm).
//
// Profile. The rail spacing (body height) is
//   h(x) = H · [ sqrt(t)·(1 − t)^b + k·t ] · sqrt(1 − exp(−(L − x)/ℓ)),   t = x/L,
// so both rails leave the snout almost vertically (h ~ sqrt(x)), the tail tapers to a tip
// about `tipHeightMm` high, and the tail closes over the last ~ℓ mm. H is chosen so that
// max h = maxHeightMm; b so that the maximum sits at ~peakFraction·L. The dorsal rail is
//   z_d = a(t)·h,  z_v = −(1 − a(t))·h,  a(t) = a0 − a1·sin(πt)   (a < 0.5: ventral deeper).
//
// Sections. A section is defined in the frame of the two rails and normalized by h: at angle
// θ ∈ [0, 2π) (θ = 0 on the dorsal rail, θ = π on the ventral one, increasing toward +y)
//   w = (1 + cos θ)/2                        (height fraction: 0 ventral rail, 1 dorsal rail)
//   η = A · (sin θ / 2) · (w + ε)^p · (1 − w + ε)^q
//   y = h·η,   z = z_v + h·w.
// p > 0 narrows the ventral half into a keel (bottom radius (A·ε^p·(1+ε)^q)²/2 · h), q < 0
// fills the dorsal half out (rounder, more box-like); A is set so that η at mid-height (w = ½) equals `halfWidthRatio`. The curve is
// smooth (analytic) in θ, neither elliptical nor symmetric top/bottom. The normalized shape
// parameters blend from `head` to `trunk` between shapeStartMm and shapeEndMm with a C2
// (smootherstep of an exponential warp that puts most of the change near the head) and are
// constant outside, so before 3 mm and after 105 mm the shape is only scaled with h.
//
// Surface parameters. truthPoint(u, v): u ∈ [0,1) around, θ = 2πu (u = 0 dorsal rail, u = ½
// ventral rail, increasing toward +y); v ∈ [0,1] from the snout pole to the tail pole with
// x(v) = L·(1 − cos πv)/2 (cosine spacing, which resolves the blunt snout and the tail tip).
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/mesh.hpp"

namespace bodymodel {

// Normalized section shape (see the header comment for the formula).
struct SectionShape {
  double halfWidthRatio = 0.2;  // η at mid-height: half-width / rail spacing
  double keelPower = 0.5;       // p: > 0 narrows the ventral half toward a keel
  double dorsalPower = -0.2;    // q: < 0 fills the dorsal half out
  double roundness = 0.08;      // ε: > 0 keeps both rail ends round (radius grows with ε)
};

struct BodyParameters {
  double lengthMm = 190.0;        // L: snout tip to tail tip
  double maxHeightMm = 28.0;      // max of h(x)
  double peakFraction = 0.30;     // where h is maximal, as a fraction of L
  double tipHeightMm = 0.6;       // k·H: the height the tail filament tapers to
  double tipClosureMm = 1.0;      // ℓ: the tail tip closes over about this length
  double dorsalFraction0 = 0.47;  // a0: z_d / h at the snout and tail
  double dorsalFraction1 = 0.10;  // a1: how much lower the dorsal share is mid-body
  double shapeStartMm = 3.0;      // the normalized section is `head` before this x
  double shapeEndMm = 105.0;      // ... and `trunk` after this x
  double shapeWarp = 3.0;         // > 0 puts more of the head→trunk change near the head
  SectionShape head{0.30, 0.15, 0.0, 0.12};
  SectionShape trunk{0.185, 0.45, -0.15, 0.35};
};

// The species parameters of the simulated A. albifrons.
BodyParameters albifronsParameters();

class ParametricBody {
 public:
  explicit ParametricBody(const BodyParameters& parameters = albifronsParameters());

  const BodyParameters& parameters() const { return p_; }
  double length() const { return p_.lengthMm; }

  // The rails (the body's curves at y = 0), analytic; x is clamped to [0, L].
  double height(double x) const;   // h = z_d − z_v
  double dorsalZ(double x) const;  // z_d > 0 inside (0, L)
  double ventralZ(double x) const; // z_v < 0 inside (0, L)
  Point3 dorsalRail(double x) const { return {x, 0.0, dorsalZ(x)}; }
  Point3 ventralRail(double x) const { return {x, 0.0, ventralZ(x)}; }

  // The normalized section shape in force at x, and its point at angle θ as (η, w):
  // y = h·η, z = z_v + h·w.
  SectionShape shapeAt(double x) const;
  Eigen::Vector2d normalizedSection(double x, double theta) const;

  // The surface point over station x at angle θ (θ = 0 dorsal rail, π ventral rail).
  Point3 pointAtX(double x, double theta) const;
  // The planar truth section at x: `count` points at equal θ steps, starting on the dorsal rail.
  std::vector<Point3> section(double x, int count) const;

  // Surface parameters (see the header comment); v is clamped to [0, 1].
  Point3 truthPoint(double u, double v) const;
  double xAtV(double v) const;
  double vAtX(double x) const;

  // Dense grid mesh, numbered like the tracking meshes: node 0 the snout pole, L−1 rings at
  // v = i/L (each starting on the dorsal rail, going toward +y, A nodes at u = j/A), the tail
  // pole last; L·A faces (triangle fans at the poles, quads between), counter-clockwise seen
  // from outside. L >= 2, A >= 3.
  Mesh mesh(int longitudinal, int around) const;

  // The lateral (x–z) silhouette as a closed polygon: the dorsal rail snout → tail, then the
  // ventral rail tail → snout (cosine-spaced x, `samplesPerRail` points each, the tips once).
  std::vector<Eigen::Vector2d> lateralOutline(int samplesPerRail = 1000) const;

  // The section's widest point at x (its largest |y|; the body is symmetric in y): its
  // half-width and its height z. Zero width at and beyond the tips.
  struct Widest {
    double halfWidth = 0.0, z = 0.0;
  };
  Widest widestPoint(double x) const;

  // The dorsal (x–y) silhouette, seen from above, as a closed polygon: the right side (+y)
  // snout → tail, then the left side tail → snout (cosine-spaced x as lateralOutline).
  std::vector<Eigen::Vector2d> dorsalOutline(int samplesPerSide = 1000) const;

  // Distance from p (body frame, mm) to the surface, by local minimization near x = p.x.
  // Accurate to ~1e-6 mm for points within a few mm of the surface.
  double distanceTo(const Point3& p) const;

 private:
  double rawProfile(double t) const;  // h / H before scaling
  BodyParameters p_;
  double exponentB_ = 1.0;
  double scaleH_ = 1.0;
};

}  // namespace bodymodel
