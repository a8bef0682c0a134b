#include "grid_lines.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace bodymodel::photo::detail {
namespace {
constexpr double kFamilyToleranceDeg = 12.0;  // a ridge point belongs to a family within this angle
constexpr int kMinLinePoints = 30;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = v.begin() + static_cast<std::ptrdiff_t>(q * (v.size() - 1));
  std::nth_element(v.begin(), k, v.end());
  return *k;
}

double evaluate(const Eigen::VectorXd& poly, double t) {
  double s = 0.0;
  for (int k = static_cast<int>(poly.size()) - 1; k >= 0; --k) s = s * t + poly(k);
  return s;
}

// Least squares s(t) of a degree, t scaled by `scale` for conditioning (returned unscaled).
Eigen::VectorXd fitPoly(const std::vector<double>& t, const std::vector<double>& s, int degree, double scale) {
  const int n = static_cast<int>(t.size());
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    double power = 1.0;
    for (int k = 0; k <= degree; ++k) a(i, k) = power, power *= t[i] / scale;
    b(i) = s[i];
  }
  Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  double f = 1.0;
  for (int k = 0; k <= degree; ++k) c(k) /= f, f *= scale;
  return c;
}

double angleDistanceDeg(double a, double b) {  // directions, modulo 180°
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}
}  // namespace

std::vector<RidgeCandidate> ridgeCandidates(const cv::Mat& levelled, double sigmaPx) {
  cv::Mat darkness = 1.0 - levelled;
  darkness = cv::max(darkness, 0.0);
  cv::Mat s;
  darkness.convertTo(s, CV_64F);
  cv::GaussianBlur(s, s, cv::Size(0, 0), sigmaPx, sigmaPx, cv::BORDER_REPLICATE);
  std::vector<RidgeCandidate> candidates;
  // The Hessian's eigenvalues of a whole row first, in a loop without branches that the
  // compiler vectorizes (the same arithmetic, so the same values); then the few line pixels.
  std::vector<double> across(static_cast<std::size_t>(s.cols)), along(static_cast<std::size_t>(s.cols));
  for (int y = 1; y + 1 < s.rows; ++y) {
    const double* up = s.ptr<double>(y - 1);
    const double* row = s.ptr<double>(y);
    const double* down = s.ptr<double>(y + 1);
    for (int x = 1; x + 1 < s.cols; ++x) {
      const double dxx = row[x + 1] - 2.0 * row[x] + row[x - 1], dyy = down[x] - 2.0 * row[x] + up[x];
      const double dxy = 0.25 * (down[x + 1] - down[x - 1] - up[x + 1] + up[x - 1]);
      const double half = 0.5 * (dxx + dyy), disc = std::sqrt(0.25 * (dxx - dyy) * (dxx - dyy) + dxy * dxy);
      across[x] = half - disc, along[x] = half + disc;  // across: the most negative curvature
    }
    for (int x = 1; x + 1 < s.cols; ++x) {
      const double l1 = across[x], l2 = along[x];
      if (!(l1 < 0.0) || std::abs(l2) > 0.5 * -l1) continue;  // a line, not a blob or a crossing
      const double gx = 0.5 * (row[x + 1] - row[x - 1]), gy = 0.5 * (down[x] - up[x]);
      const double dxx = row[x + 1] - 2.0 * row[x] + row[x - 1], dyy = down[x] - 2.0 * row[x] + up[x];
      const double dxy = 0.25 * (down[x + 1] - down[x - 1] - up[x + 1] + up[x - 1]);
      Eigen::Vector2d n = std::abs(dxx - l1) > std::abs(dyy - l1) ? Eigen::Vector2d(dxy, l1 - dxx) : Eigen::Vector2d(l1 - dyy, dxy);
      if (n.norm() < 1e-12) n = std::abs(dxx) > std::abs(dyy) ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
      n.normalize();
      const double t = -(n.x() * gx + n.y() * gy) / l1;
      if (std::abs(t * n.x()) > 0.5 || std::abs(t * n.y()) > 0.5) continue;
      candidates.push_back({{Eigen::Vector2d(x + t * n.x(), y + t * n.y()), n, -l1}, x, y});
    }
  }
  return candidates;
}

std::vector<RidgePoint> strongRidges(const std::vector<RidgeCandidate>& candidates, const cv::Mat& excluded) {
  std::vector<const RidgePoint*> kept;
  std::vector<double> strengths;
  for (const auto& c : candidates)
    if (!excluded.at<std::uint8_t>(c.y, c.x)) kept.push_back(&c.ridge), strengths.push_back(c.ridge.strength);
  const double threshold = 0.3 * percentile(strengths, 0.99);
  std::vector<RidgePoint> out;
  for (const RidgePoint* r : kept)
    if (r->strength > threshold) out.push_back(*r);
  return out;
}

GridLines groupGridLines(const std::vector<RidgePoint>& points, const Eigen::Vector2d& centre) {
  GridLines out;
  if (points.size() < 2 * kMinLinePoints) return out;
  // The two dominant line directions (histogram of directions, 1° bins, circular smoothing).
  std::vector<double> histogram(180, 0.0), angle(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d d(-points[i].normal.y(), points[i].normal.x());
    double a = std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
    a = std::fmod(a + 360.0, 180.0);
    angle[i] = a;
    histogram[static_cast<std::size_t>(a) % 180] += points[i].strength;
  }
  std::vector<double> smooth(180, 0.0);
  for (int i = 0; i < 180; ++i)
    for (int k = -4; k <= 4; ++k) smooth[i] += histogram[(i + k + 180) % 180] * std::exp(-0.5 * k * k / 4.0);
  const int first = static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  int second = (first + 90) % 180;
  for (int k = -25; k <= 25; ++k)
    if (smooth[(first + 90 + k + 180) % 180] > smooth[second]) second = (first + 90 + k + 180) % 180;
  const double peaks[2] = {first + 0.5, second + 0.5};
  // families[0]: the one nearer the image x axis.
  const bool swap = std::abs(std::cos(peaks[0] * std::numbers::pi / 180.0)) < std::abs(std::cos(peaks[1] * std::numbers::pi / 180.0));
  std::vector<double> spacings;
  for (int f = 0; f < 2; ++f) {
    const double peak = peaks[swap ? 1 - f : f];
    // The family's mean direction (doubled angles), its normal pointing +y (family 0) or +x (family 1).
    Eigen::Vector2d doubled = Eigen::Vector2d::Zero();
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (angleDistanceDeg(angle[i], peak) < kFamilyToleranceDeg) {
        members.push_back(i);
        const double a2 = 2.0 * angle[i] * std::numbers::pi / 180.0;
        doubled += points[i].strength * Eigen::Vector2d(std::cos(a2), std::sin(a2));
      }
    if (members.size() < static_cast<std::size_t>(2 * kMinLinePoints)) return GridLines{};
    const double a = 0.5 * std::atan2(doubled.y(), doubled.x());
    Eigen::Vector2d d(std::cos(a), std::sin(a)), n(-d.y(), d.x());
    if ((f == 0 ? n.y() : n.x()) < 0.0) n = -n, d = -d;
    std::vector<double> ts(members.size()), ss(members.size());
    double tLo = 1e300, tHi = -1e300, sLo = 1e300, sHi = -1e300;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const Eigen::Vector2d q = points[members[k]].p - centre;
      ts[k] = q.dot(d), ss[k] = q.dot(n);
      tLo = std::min(tLo, ts[k]), tHi = std::max(tHi, ts[k]), sLo = std::min(sLo, ss[k]), sHi = std::max(sHi, ss[k]);
    }
    // Seeds: peaks of the offsets' histogram (1 px bins, smoothed), at least 8 px apart.
    const int bins = static_cast<int>(std::ceil(sHi - sLo)) + 1;
    std::vector<double> counts(bins, 0.0), counted(bins, 0.0);
    for (double s : ss) counts[std::clamp(static_cast<int>(s - sLo), 0, bins - 1)] += 1.0;
    for (int i = 0; i < bins; ++i)
      for (int k = -6; k <= 6; ++k)
        if (i + k >= 0 && i + k < bins) counted[i] += counts[i + k] * std::exp(-0.5 * k * k / 4.0);
    std::vector<int> seeds;
    const double tallest = *std::max_element(counted.begin(), counted.end());
    for (int i = 0; i < bins; ++i) {
      bool isPeak = counted[i] >= 0.1 * tallest;
      for (int k = -8; k <= 8 && isPeak; ++k)
        if (k != 0 && i + k >= 0 && i + k < bins && (counted[i + k] > counted[i] || (counted[i + k] == counted[i] && k < 0))) isPeak = false;
      if (isPeak) seeds.push_back(i);
    }
    std::vector<GridLine> lines;
    const double tScale = std::max(1.0, 0.5 * (tHi - tLo));
    for (std::size_t si = 0; si < seeds.size(); ++si) {
      const double seed = sLo + seeds[si] + 0.5;
      const double gapBelow = si > 0 ? seeds[si] - seeds[si - 1] : 1e9, gapAbove = si + 1 < seeds.size() ? seeds[si + 1] - seeds[si] : 1e9;
      const double reach = std::max(4.0, 0.3 * std::min(gapBelow, gapAbove));
      // Straight through the seed's points, then a cubic through the points near the curve.
      Eigen::VectorXd poly = Eigen::VectorXd::Constant(1, seed);
      double tolerance = reach;
      for (int round = 0; round < 4; ++round) {
        std::vector<double> lt, ls;
        for (std::size_t k = 0; k < ts.size(); ++k)
          if (std::abs(ss[k] - evaluate(poly, ts[k])) < tolerance) lt.push_back(ts[k]), ls.push_back(ss[k]);
        if (lt.size() < static_cast<std::size_t>(kMinLinePoints)) {
          poly.resize(0);
          break;
        }
        poly = fitPoly(lt, ls, round == 0 ? 1 : 3, tScale);
        tolerance = round == 0 ? 3.0 : 1.5;
      }
      if (poly.size() == 0) continue;
      GridLine line;
      line.direction = d;
      line.normal = n;
      line.poly = poly;
      line.offsetAtCentre = poly(0);
      for (std::size_t k = 0; k < ts.size(); ++k)
        if (std::abs(ss[k] - evaluate(poly, ts[k])) < 1.5) line.points.push_back(points[members[k]].p);
      if (line.points.size() >= static_cast<std::size_t>(kMinLinePoints)) lines.push_back(std::move(line));
    }
    std::sort(lines.begin(), lines.end(), [](const GridLine& x, const GridLine& y) { return x.offsetAtCentre < y.offsetAtCentre; });
    // Two seeds on one line: keep the better supported.
    std::vector<GridLine> distinct;
    for (auto& line : lines) {
      if (!distinct.empty() && line.offsetAtCentre - distinct.back().offsetAtCentre < 4.0) {
        if (line.points.size() > distinct.back().points.size()) distinct.back() = std::move(line);
        continue;
      }
      distinct.push_back(std::move(line));
    }
    if (distinct.size() < 2) return GridLines{};
    std::vector<double> gaps;
    for (std::size_t i = 1; i < distinct.size(); ++i) gaps.push_back(distinct[i].offsetAtCentre - distinct[i - 1].offsetAtCentre);
    const double spacing = percentile(gaps, 0.5);
    // Number the lines by their spacing (a missing line leaves a gap of two steps); a line
    // closer than half a step to the previous one is no grid line.
    std::vector<GridLine> numbered{distinct.front()};
    for (std::size_t i = 1; i < distinct.size(); ++i) {
      const int steps = static_cast<int>(std::lround((distinct[i].offsetAtCentre - numbered.back().offsetAtCentre) / spacing));
      if (steps < 1) continue;
      distinct[i].index = numbered.back().index + steps;
      numbered.push_back(std::move(distinct[i]));
    }
    spacings.push_back(spacing);
    out.family[f] = std::move(numbered);
  }
  out.spacingPx = 0.5 * (spacings[0] + spacings[1]);
  return out;
}

std::vector<Intersection> intersectGridLines(const GridLines& lines, const Eigen::Vector2d& centre, const cv::Mat& excluded) {
  std::vector<Intersection> out;
  const double reach = 0.6 * lines.spacingPx, support = 0.25 * lines.spacingPx;
  // The line's points near t0 on it, as (t − t0, s), fitted by a quadratic; empty if unsupported.
  const auto localFit = [&](const GridLine& line, double t0, Eigen::VectorXd& poly) {
    std::vector<double> lt, ls;
    double nearest = 1e300;
    for (const auto& p : line.points) {
      const Eigen::Vector2d q = p - centre;
      const double t = q.dot(line.direction) - t0;
      if (std::abs(t) > reach) continue;
      lt.push_back(t), ls.push_back(q.dot(line.normal));
      nearest = std::min(nearest, std::abs(t));
    }
    if (lt.size() < 8 || nearest > support) return false;
    poly = fitPoly(lt, ls, 2, reach);
    // One pass without the points far off the fit (a stray ridge point, a blemish).
    double sum = 0.0;
    for (std::size_t i = 0; i < lt.size(); ++i) sum += std::pow(ls[i] - evaluate(poly, lt[i]), 2);
    const double limit = std::max(0.3, 3.0 * std::sqrt(sum / lt.size()));
    std::vector<double> kt, ks;
    for (std::size_t i = 0; i < lt.size(); ++i)
      if (std::abs(ls[i] - evaluate(poly, lt[i])) < limit) kt.push_back(lt[i]), ks.push_back(ls[i]);
    if (kt.size() < 8) return false;
    poly = fitPoly(kt, ks, 2, reach);
    return true;
  };
  // Where s_a(t_a) and s_b(t_b) meet: fixed-point iteration on the two offsets.
  const auto meet = [&](const GridLine& a, const GridLine& b, const auto& sa, const auto& sb) {
    Eigen::Matrix2d m;
    m.row(0) = a.normal.transpose();
    m.row(1) = b.normal.transpose();
    const Eigen::Matrix2d inverse = m.inverse();
    Eigen::Vector2d q = Eigen::Vector2d::Zero();
    for (int i = 0; i < 8; ++i) q = inverse * Eigen::Vector2d(sa(q.dot(a.direction)), sb(q.dot(b.direction)));
    return q;
  };
  for (const GridLine& a : lines.family[0]) {
    for (const GridLine& b : lines.family[1]) {
      const auto ga = [&](double t) { return evaluate(a.poly, t); };
      const auto gb = [&](double t) { return evaluate(b.poly, t); };
      const Eigen::Vector2d rough = meet(a, b, ga, gb);
      const double ta = rough.dot(a.direction), tb = rough.dot(b.direction);
      Eigen::VectorXd pa, pb;
      if (!localFit(a, ta, pa) || !localFit(b, tb, pb)) continue;
      const auto la = [&](double t) { return evaluate(pa, t - ta); };
      const auto lb = [&](double t) { return evaluate(pb, t - tb); };
      const Eigen::Vector2d p = centre + meet(a, b, la, lb);
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x < 2 || y < 2 || x >= excluded.cols - 2 || y >= excluded.rows - 2 || excluded.at<std::uint8_t>(y, x)) continue;
      out.push_back({p, a.index, b.index});
    }
  }
  return out;
}

}  // namespace bodymodel::photo::detail
