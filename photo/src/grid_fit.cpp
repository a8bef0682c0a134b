#include "grid_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace bodymodel::photo::detail {
namespace {
// Similarity that moves points to their centroid and a mean distance of √2.
Eigen::Matrix3d normalizing(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double distance = 0.0;
  for (const auto& p : points) distance += (p - mean).norm();
  const double s = std::sqrt(2.0) * points.size() / std::max(distance, 1e-12);
  Eigen::Matrix3d t;
  t << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return t;
}

Eigen::Vector2d apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * p.homogeneous();
  return q.head<2>() / q.z();
}
}  // namespace

Eigen::Vector2d PlaneToImage::ideal(const Eigen::Vector2d& grid) const { return apply(h, grid); }

Eigen::Vector2d PlaneToImage::image(const Eigen::Vector2d& grid) const {
  const Eigen::Vector2d d = ideal(grid) - centre;
  return centre + d * (1.0 + k1 * d.squaredNorm() / (radius * radius));
}

Eigen::Vector2d PlaneToImage::undistort(const Eigen::Vector2d& image) const {
  const Eigen::Vector2d d = image - centre;
  Eigen::Vector2d u = d;
  for (int i = 0; i < 30; ++i) u = d / (1.0 + k1 * u.squaredNorm() / (radius * radius));
  return centre + u;
}

Eigen::Vector2d PlaneToImage::toGrid(const Eigen::Vector2d& image) const { return apply(h.inverse(), undistort(image)); }

Eigen::Matrix3d directLinearTransform(const std::vector<Eigen::Vector2d>& grid, const std::vector<Eigen::Vector2d>& image) {
  const Eigen::Matrix3d tg = normalizing(grid), ti = normalizing(image);
  const int n = static_cast<int>(grid.size());
  Eigen::MatrixXd a(2 * n, 9);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d g = apply(tg, grid[i]), p = apply(ti, image[i]);
    a.row(2 * i) << -g.x(), -g.y(), -1, 0, 0, 0, p.x() * g.x(), p.x() * g.y(), p.x();
    a.row(2 * i + 1) << 0, 0, 0, -g.x(), -g.y(), -1, p.y() * g.x(), p.y() * g.y(), p.y();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd v = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
  Eigen::Matrix3d h = ti.inverse() * hn * tg;
  return h / h(2, 2);
}

PlaneToImage refine(const std::vector<Eigen::Vector2d>& grid, const std::vector<Eigen::Vector2d>& image, PlaneToImage start,
                    bool withK1) {
  // Parameters in normalized coordinates (all of order 1): Hn = Ti · H · Tg⁻¹, hn33 = 1.
  const Eigen::Matrix3d tg = normalizing(grid), ti = normalizing(image);
  Eigen::Matrix3d hn = ti * start.h * tg.inverse();
  hn /= hn(2, 2);
  const int count = withK1 ? 9 : 8, n = static_cast<int>(grid.size());
  Eigen::VectorXd x(count);
  for (int k = 0; k < 8; ++k) x(k) = hn(k / 3, k % 3);
  if (withK1) x(8) = start.k1;
  const auto model = [&](const Eigen::VectorXd& v) {
    PlaneToImage m = start;
    Eigen::Matrix3d h;
    h << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), 1.0;
    m.h = ti.inverse() * h * tg;
    m.h /= m.h(2, 2);
    m.k1 = withK1 ? v(8) : start.k1;
    return m;
  };
  const auto residuals = [&](const Eigen::VectorXd& v) {
    const PlaneToImage m = model(v);
    Eigen::VectorXd r(2 * n);
    for (int i = 0; i < n; ++i) r.segment<2>(2 * i) = m.image(grid[i]) - image[i];
    return r;
  };
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm(), lambda = 1e-3;
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::MatrixXd j(2 * n, count);
    for (int k = 0; k < count; ++k) {
      const double step = 1e-7 * std::max(1.0, std::abs(x(k)));
      Eigen::VectorXd plus = x, minus = x;
      plus(k) += step, minus(k) -= step;
      j.col(k) = (residuals(plus) - residuals(minus)) / (2.0 * step);
    }
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd jtr = j.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd delta = damped.ldlt().solve(-jtr);
      const Eigen::VectorXd trial = x + delta;
      const Eigen::VectorXd rt = residuals(trial);
      if (rt.squaredNorm() < cost) {
        const double gain = cost - rt.squaredNorm();
        x = trial, r = rt, cost = rt.squaredNorm(), lambda = std::max(1e-12, lambda * 0.3);
        improved = true;
        if (gain < 1e-12 * std::max(1.0, cost)) iteration = 1000;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return model(x);
}

}  // namespace bodymodel::photo::detail
