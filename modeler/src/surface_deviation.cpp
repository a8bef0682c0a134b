// Distances to the body surface: closest points, the sorted sample grid that seeds them, and
// the deviation report of the digitized points (declared in sweep.hpp).
#include "bodymodel/sweep.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "bodymodel/bspline_basis.hpp"
#include "occ_geometry.hpp"

namespace bodymodel {
namespace {
using detail::toPoint;
}  // namespace

double closestPointOnSurface(const Geom_BSplineSurface& surface, const Point3& p, double& u, double& v) {
  double distance = 0.0;
  double damping = 1e-9;
  for (int iter = 0; iter < 30; ++iter) {
    gp_Pnt s;
    gp_Vec su, sv;
    surface.D1(u, v, s, su, sv);
    const Eigen::Vector3d r = toPoint(s) - p, a(su.X(), su.Y(), su.Z()), b(sv.X(), sv.Y(), sv.Z());
    distance = r.norm();
    Eigen::Matrix2d h;
    h << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
    h += damping * (h.trace() + 1e-12) * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d g(r.dot(a), r.dot(b));
    Eigen::Vector2d step = -h.ldlt().solve(g);
    step = step.cwiseMax(-0.02).cwiseMin(0.02);
    double nu = wrapPeriodic(u + step.x()), nv = std::clamp(v + step.y(), 0.0, 1.0);
    const double trial = (toPoint(surface.Value(nu, nv)) - p).norm();
    if (trial > distance) {
      damping *= 10;
      if (damping > 1e6) break;
      continue;
    }
    damping = std::max(damping * 0.3, 1e-12);
    u = nu;
    v = nv;
    distance = trial;
    if (step.norm() < 1e-11) break;
  }
  return distance;
}

SurfaceDistance::SurfaceDistance(const Geom_BSplineSurface& surface, int around, int along) : surface_(surface) {
  samples_.reserve(static_cast<std::size_t>(around) * (along + 1));
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double u = double(i) / around, v = double(j) / along;
      samples_.push_back({toPoint(surface.Value(u, v)), u, v});
    }
  std::sort(samples_.begin(), samples_.end(), [](const Sample& a, const Sample& b) { return a.point.x() < b.point.x(); });
}

double SurfaceDistance::operator()(const Point3& p, double* uOut, double* vOut) const {
  const Sample* best = nullptr;
  double bestD = 1e300;
  // Widen the x window until it holds a sample closer than the window is wide.
  for (double window = 2.0; !best || std::sqrt(bestD) > window; window *= 2.0) {
    const auto lo = std::lower_bound(samples_.begin(), samples_.end(), p.x() - window,
                                     [](const Sample& s, double x) { return s.point.x() < x; });
    const auto hi = std::upper_bound(samples_.begin(), samples_.end(), p.x() + window,
                                     [](double x, const Sample& s) { return x < s.point.x(); });
    for (auto it = lo; it != hi; ++it) {
      const double d = (it->point - p).squaredNorm();
      if (d < bestD) bestD = d, best = &*it;
    }
    if (window > 1e6) break;
  }
  double u = best->u, v = best->v;
  const double d = closestPointOnSurface(surface_, p, u, v);
  if (uOut) *uOut = u;
  if (vOut) *vOut = v;
  return d;
}

SurfaceDeviation measureDeviation(const Geom_BSplineSurface& surface, const CurveSet& curves) {
  SurfaceDeviation result;
  const SurfaceDistance distance(surface);
  std::vector<PointDeviation> all;
  double sumAll = 0.0;
  auto measureCurve = [&](const FairedCurve& c) {
    CurveDeviation d{c.name, c.role, c.points.size(), 0.0, 0.0};
    double sum = 0.0;
    for (const DigitizedPoint& dp : c.points) {
      const double dist = distance(dp.position);
      sum += dist * dist;
      d.maxMm = std::max(d.maxMm, dist);
      all.push_back({dp.source, c.name, dist});
    }
    sumAll += sum;
    d.rmsMm = c.points.empty() ? 0.0 : std::sqrt(sum / c.points.size());
    result.curves.push_back(d);
  };
  measureCurve(curves.dorsalRail);
  measureCurve(curves.ventralRail);
  for (const FairedCurve& s : curves.sections) measureCurve(s);
  result.points = all.size();
  result.rmsMm = all.empty() ? 0.0 : std::sqrt(sumAll / all.size());
  for (const auto& c : result.curves) result.maxMm = std::max(result.maxMm, c.maxMm);
  result.each = all;
  std::stable_sort(all.begin(), all.end(), [](const PointDeviation& a, const PointDeviation& b) { return a.distanceMm > b.distanceMm; });
  all.resize(std::min<std::size_t>(all.size(), 10));
  result.worst = std::move(all);
  return result;
}

}  // namespace bodymodel
