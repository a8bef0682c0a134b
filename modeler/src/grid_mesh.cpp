#include "bodymodel/grid_mesh.hpp"

#include <Geom_BSplineSurface.hxx>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "bodymodel/arc_length.hpp"
#include "bodymodel/error.hpp"
#include "surface_evaluator.hpp"

namespace bodymodel {
namespace {

using detail::SurfaceEvaluator;
using detail::Vec3;

// Samples along v used to measure midline arc length and profile curvature.
constexpr int kMidlineSamples = 4096;

// v of the L+1 stations (first = snout pole, last = tail pole).
std::vector<double> stationParameters(const SurfaceEvaluator& eval, int stations, StationSpacing spacing) {
  const double half = 0.5 * eval.uPeriod();
  std::vector<double> vs(kMidlineSamples + 1);
  std::vector<Vec3> mid(vs.size()), dorsal(vs.size()), ventral(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    vs[i] = eval.v0() + (eval.v1() - eval.v0()) * static_cast<double>(i) / kMidlineSamples;
    const auto line = eval.isoV(vs[i]);
    dorsal[i] = eval.point(line, eval.u0());
    ventral[i] = eval.point(line, eval.u0() + half);
    mid[i] = 0.5 * (dorsal[i] + ventral[i]);
  }
  // Density per sample interval: 1 for arc length; for curvature, half uniform and half ∝ √κ
  // of the profiles (κ from the turning angle between neighbouring chords).
  std::vector<double> weight(vs.size(), 0.0);
  if (spacing == StationSpacing::Curvature) {
    auto turning = [](const std::vector<Vec3>& c, std::size_t i) {
      const Vec3 a = c[i] - c[i - 1], b = c[i + 1] - c[i];
      const double la = a.norm(), lb = b.norm();
      if (la <= 0 || lb <= 0) return 0.0;
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      return angle / (0.5 * (la + lb));  // curvature, 1/mm
    };
    for (std::size_t i = 1; i + 1 < vs.size(); ++i)
      weight[i] = 0.5 * (std::sqrt(turning(dorsal, i)) + std::sqrt(turning(ventral, i)));
    weight[0] = weight[1];
    weight.back() = weight[weight.size() - 2];
  }
  const std::vector<double> length = cumulativeLengths(mid);
  std::vector<double> curv(vs.size(), 0.0);
  for (std::size_t i = 1; i < vs.size(); ++i)
    curv[i] = curv[i - 1] + 0.5 * (weight[i] + weight[i - 1]) * (mid[i] - mid[i - 1]).norm();
  if (length.back() <= 0) throwGeometryError("the surface midline has zero length");
  std::vector<double> measure(vs.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    measure[i] = length[i] / length.back();
    if (spacing == StationSpacing::Curvature && curv.back() > 0)
      measure[i] = 0.5 * measure[i] + 0.5 * curv[i] / curv.back();
  }
  std::vector<double> out(static_cast<std::size_t>(stations) + 1);
  out.front() = eval.v0();
  out.back() = eval.v1();
  for (int k = 1; k < stations; ++k)
    out[static_cast<std::size_t>(k)] = interpolateIncreasing(measure, vs, static_cast<double>(k) / stations);
  return out;
}

// A nodes of the ring at v, equal arc length, the first at the dorsal seam u0.
void appendRing(const SurfaceEvaluator& eval, double v, int around, std::vector<Vec3>& nodes) {
  const auto line = eval.isoV(v);
  const int samples = std::max(512, 64 * around);
  std::vector<double> us(static_cast<std::size_t>(samples) + 1);
  for (std::size_t i = 0; i < us.size(); ++i) us[i] = eval.u0() + eval.uPeriod() * static_cast<double>(i) / samples;
  const ArcLengthTable ring = ArcLengthTable::sampled(std::move(us), [&](double u) { return eval.point(line, u); });
  for (int k = 0; k < around; ++k) {
    const double u = k == 0 ? eval.u0() : ring.parameterAt(ring.length() * k / around);
    nodes.push_back(eval.point(line, u));
  }
}

}  // namespace

Eigen::Vector3d midlinePoint(const Geom_BSplineSurface& surface, double v) {
  const SurfaceEvaluator eval(surface);
  const auto line = eval.isoV(v);
  return 0.5 * (eval.point(line, eval.u0()) + eval.point(line, eval.u0() + 0.5 * eval.uPeriod()));
}

std::vector<double> gridStationParameters(const Geom_BSplineSurface& surface, const GridMeshOptions& options) {
  if (options.stations < 2)
    throwInputError({}, fmt::format("grid mesh: stations (L) must be at least 2, got {}", options.stations));
  return stationParameters(SurfaceEvaluator(surface), options.stations, options.spacing);
}

Eigen::Vector3d sectionCentroid(const Geom_BSplineSurface& surface, double v) {
  constexpr int kSamples = 512;
  const SurfaceEvaluator eval(surface);
  const auto line = eval.isoV(v);
  std::vector<Vec3> ring(kSamples);
  for (int i = 0; i < kSamples; ++i) ring[static_cast<std::size_t>(i)] = eval.point(line, eval.u0() + eval.uPeriod() * i / kSamples);
  double area2 = 0.0, cy = 0.0, cz = 0.0, length = 0.0, cx = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % ring.size()];
    const double cross = a.y() * b.z() - b.y() * a.z();  // shoelace in the y-z plane
    area2 += cross;
    cy += (a.y() + b.y()) * cross;
    cz += (a.z() + b.z()) * cross;
    const double edge = (b - a).norm();
    length += edge;
    cx += 0.5 * (a.x() + b.x()) * edge;
  }
  // A pole (or a section too small to have an area) is its own centroid.
  if (length <= 1e-12 || std::abs(area2) <= 1e-12 * length * length) {
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : ring) mean += p;
    return mean / static_cast<double>(ring.size());
  }
  return {cx / length, cy / (3.0 * area2), cz / (3.0 * area2)};
}

double signedVolume(const Mesh& mesh) {
  double six = 0.0;
  for (const auto& f : mesh.faces) {
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    const Vec3& a = mesh.vertices[f[0]];
    for (int k = 1; k + 1 < corners; ++k) six += a.dot(mesh.vertices[f[k]].cross(mesh.vertices[f[k + 1]]));
  }
  return six / 6.0;
}

Mesh makeGridMesh(const Geom_BSplineSurface& surface, const GridMeshOptions& options) {
  if (options.stations < 2)
    throwInputError({}, fmt::format("grid mesh: stations (L) must be at least 2, got {}", options.stations));
  if (options.around < 3)
    throwInputError({}, fmt::format("grid mesh: faces around (A) must be at least 3, got {}", options.around));
  const SurfaceEvaluator eval(surface);
  const int L = options.stations, A = options.around;
  const std::vector<double> vs = stationParameters(eval, L, options.spacing);

  Mesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(L - 1) * A + 2);
  mesh.vertices.push_back(eval.point(eval.isoV(vs.front()), eval.u0()));
  for (int k = 1; k < L; ++k) appendRing(eval, vs[static_cast<std::size_t>(k)], A, mesh.vertices);
  mesh.vertices.push_back(eval.point(eval.isoV(vs.back()), eval.u0()));

  using Index = std::uint32_t;
  const Index tail = static_cast<Index>(mesh.vertices.size() - 1);
  auto ring = [A](int k, int i) { return static_cast<Index>(1 + (k - 1) * A + (i % A)); };
  mesh.faces.reserve(static_cast<std::size_t>(L) * A);
  // Outward = S_v × S_u: the order (u, v) → (u, v+dv) → (u+du, v+dv) → (u+du, v).
  for (int i = 0; i < A; ++i) mesh.faces.push_back({0, ring(1, i), ring(1, i + 1), Mesh::kNone});
  for (int k = 1; k + 1 < L; ++k)
    for (int i = 0; i < A; ++i) mesh.faces.push_back({ring(k, i), ring(k + 1, i), ring(k + 1, i + 1), ring(k, i + 1)});
  for (int i = 0; i < A; ++i) mesh.faces.push_back({ring(L - 1, i), tail, ring(L - 1, i + 1), Mesh::kNone});
  return mesh;
}

}  // namespace bodymodel
