#include "bodymodel/photo/registration.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "bodymodel/error.hpp"
#include "bodymodel/photo_correction.hpp"

namespace bodymodel::photo {
namespace {

using Points = std::vector<Eigen::Vector2d>;

Eigen::Vector2d transform(const Eigen::Matrix3d& t, const Eigen::Vector2d& p) {
  return t.topLeftCorner<2, 2>() * p + t.topRightCorner<2, 1>();
}

// A closed polyline resampled at `spacing` of arc length.
Points resampleClosed(const Points& outline, double spacing) {
  Points out;
  const std::size_t n = outline.size();
  double carried = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = outline[i], b = outline[(i + 1) % n];
    const double length = (b - a).norm();
    double s = carried;
    while (s < length) {
      out.push_back(a + (b - a) * (s / length));
      s += spacing;
    }
    carried = s - length;
  }
  return out;
}

// Closest points on a polyline (closed: its last point joins its first), through CGAL's AABB
// tree of its segments (in the z = 0 plane): ICP asks for every photo point at every step.
class ClosestOnOutline {
 public:
  explicit ClosestOnOutline(const Points& outline) {
    const std::size_t n = outline.size();
    segments_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d &a = outline[i], &b = outline[(i + 1) % n];
      segments_.emplace_back(Kernel::Point_3(a.x(), a.y(), 0.0), Kernel::Point_3(b.x(), b.y(), 0.0));
    }
    tree_.insert(segments_.begin(), segments_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  ClosestOnOutline(const ClosestOnOutline&) = delete;  // the tree points into segments_
  ClosestOnOutline& operator=(const ClosestOnOutline&) = delete;
  struct Hit {
    Eigen::Vector2d point;
    Eigen::Vector2d normal;  // of the segment it lies on (unit)
  };
  Hit operator()(const Eigen::Vector2d& q) const {
    const auto [c, segment] = tree_.closest_point_and_primitive(Kernel::Point_3(q.x(), q.y(), 0.0));
    const Eigen::Vector2d a(segment->source().x(), segment->source().y()), b(segment->target().x(), segment->target().y());
    Eigen::Vector2d n(a.y() - b.y(), b.x() - a.x());
    n = n.norm() > 0.0 ? Eigen::Vector2d(n.normalized()) : Eigen::Vector2d(0.0, 1.0);
    return {Eigen::Vector2d(c.x(), c.y()), n};
  }

 private:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Segments = std::vector<Kernel::Segment_3>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, Segments::const_iterator>>>;
  Segments segments_;
  Tree tree_;
};

struct Fit {
  Eigen::Matrix3d gridToBody = Eigen::Matrix3d::Identity();
  double rmsMm = std::numeric_limits<double>::infinity();
};

// Trimmed ICP from a start: each step pairs every photo point with its closest model point and
// fits the similarity to the closest `trim` share of the pairs (point to point, by Umeyama:
// point-to-line steps with a free scale can collapse the outline onto a point of the model's).
Fit icp(const Points& photo, const ClosestOnOutline& closest, Eigen::Matrix3d start, const RegistrationOptions& o) {
  Fit fit;
  fit.gridToBody = start;
  const std::size_t n = photo.size();
  std::vector<double> d(n);
  std::vector<ClosestOnOutline::Hit> hits(n);
  std::vector<Eigen::Vector2d> moved(n);
  std::vector<std::size_t> order(n);
  const std::size_t keep = std::max<std::size_t>(3, static_cast<std::size_t>(o.trimFraction * n));
  for (int it = 0; it < o.iterations; ++it) {
    for (std::size_t i = 0; i < n; ++i) {
      moved[i] = transform(fit.gridToBody, photo[i]);
      hits[i] = closest(moved[i]);
      d[i] = (hits[i].point - moved[i]).norm();
    }
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep - 1), order.end(),
                     [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
    double sum = 0.0;
    std::vector<Eigen::Vector2d> q;
    std::vector<ClosestOnOutline::Hit> h;
    for (std::size_t k = 0; k < keep; ++k) {
      q.push_back(moved[order[k]]);
      h.push_back(hits[order[k]]);
      sum += d[order[k]] * d[order[k]];
    }
    fit.rmsMm = std::sqrt(sum / keep);
    Eigen::Matrix2Xd src(2, static_cast<Eigen::Index>(keep)), dst(2, static_cast<Eigen::Index>(keep));
    for (std::size_t k = 0; k < keep; ++k) src.col(static_cast<Eigen::Index>(k)) = q[k], dst.col(static_cast<Eigen::Index>(k)) = h[k].point;
    const Eigen::Matrix3d step = Eigen::umeyama(src, dst, true);
    fit.gridToBody = step * fit.gridToBody;
    if ((step - Eigen::Matrix3d::Identity()).norm() < 1e-10) break;
  }
  return fit;
}

// The starts: the photo's principal axis onto the body axis, the snout at either end, as taken
// (proper) or mirrored; the photo's centroid onto the model's, its extent onto the body length.
std::vector<std::pair<Eigen::Matrix3d, bool>> starts(const Points& photo, const Points& model, double bodyLengthMm) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero(), cm = Eigen::Vector2d::Zero();
  for (const auto& p : photo) c += p;
  c /= static_cast<double>(photo.size());
  for (const auto& p : model) cm += p;
  cm /= static_cast<double>(model.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : photo) cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d u = eig.eigenvectors().col(1);  // the largest
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : photo) lo = std::min(lo, (p - c).dot(u)), hi = std::max(hi, (p - c).dot(u));
  const double scale = bodyLengthMm / std::max(hi - lo, 1e-9);
  std::vector<std::pair<Eigen::Matrix3d, bool>> out;
  for (int mirrored = 0; mirrored < 2; ++mirrored)
    for (int flip = 0; flip < 2; ++flip) {
      const Eigen::Vector2d ex = flip ? Eigen::Vector2d(-u) : u;
      // Rows: body x along ex; body z along ex turned by +90° (proper) or −90° (mirrored).
      const Eigen::Vector2d ez = mirrored ? Eigen::Vector2d(ex.y(), -ex.x()) : Eigen::Vector2d(-ex.y(), ex.x());
      Eigen::Matrix2d r;
      r.row(0) = ex.transpose();
      r.row(1) = ez.transpose();
      Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
      t.topLeftCorner<2, 2>() = scale * r;
      t.topRightCorner<2, 1>() = cm - scale * r * c;
      out.emplace_back(t, mirrored == 1);
    }
  return out;
}

enum class View { Lateral, Dorsal };

// Refines the placement (scale kept) on the head: a rigid point-to-line fit of the photo's dorsal edge and
// snout against the model's, from the snout to anchorEnd of the length (the belly is left out:
// a distension starts in the head); on a top photo both edges of the head.
Eigen::Matrix3d anchorOnHead(const Eigen::Matrix3d& gridToBody, const Points& photo, const Points& model,
                             double bodyLengthMm, double anchorStart, double anchorEnd, View view, const RegistrationOptions& o) {
  const double xEnd = anchorEnd * bodyLengthMm, xSnout = anchorStart * bodyLengthMm;
  std::vector<double> stations;
  for (double x = 0.0; x <= xEnd + 5.0; x += 0.5) stations.push_back(x);
  const LateralEdges edges = edgesAt(model, stations);
  auto midline = [&](double x) {  // the model's midline at x (nearest station)
    const auto it = std::lower_bound(edges.x.begin(), edges.x.end(), x);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - edges.x.begin()), edges.x.size() - 1);
    return 0.5 * (edges.dorsalZ[i] + edges.ventralZ[i]);
  };
  auto inHead = [&](const Eigen::Vector2d& p) {
    return p.x() <= xEnd && (view == View::Dorsal || p.x() <= xSnout || p.y() >= midline(p.x()));
  };
  Points head;
  for (const auto& p : model)
    if (inHead(p)) head.push_back(p);
  if (head.size() < 10 || edges.x.empty()) return gridToBody;
  const ClosestOnOutline closest(head);  // an open piece: its closing segment runs inside the body, away from the edge
  Eigen::Matrix3d t = gridToBody;
  // The mean squared distance of the step's points (those on the head before it) moved by m:
  // on a fixed set, so that a step cannot gain by moving points off the head.
  auto meanSquaredDistance = [&](const std::vector<Eigen::Vector2d>& points, const Eigen::Matrix3d& m) {
    double sum = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector2d q = transform(m, p);
      sum += (closest(q).point - q).squaredNorm();
    }
    return sum / static_cast<double>(points.size());
  };
  constexpr int kStepHalvings = 12;
  // Point-to-line steps (Gauss–Newton on the turn about the pieces' centroid and the shift):
  // point-to-point steps slide along a curved edge only slowly, and on the short, convex head
  // they stopped where their start left them (the pitch of one photo differed by 0.004 rad
  // between two starts).
  for (int it = 0; it < o.iterations; ++it) {
    std::vector<Eigen::Vector2d> src;
    std::vector<ClosestOnOutline::Hit> hits;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& p : photo) {
      const Eigen::Vector2d q = transform(t, p);
      if (!inHead(q)) continue;
      src.push_back(q);
      hits.push_back(closest(q));
      centroid += q;
    }
    if (src.size() < 10) break;
    centroid /= static_cast<double>(src.size());
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < src.size(); ++k) {
      const Eigen::Vector2d& n = hits[k].normal;
      const Eigen::Vector2d d = src[k] - centroid;
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(Eigen::Vector2d(-d.y(), d.x())));
      const double r = n.dot(src[k] - hits[k].point);
      normal += j * j.transpose();
      rhs -= r * j;
    }
    const Eigen::Vector3d delta = normal.ldlt().solve(rhs);
    if (!delta.allFinite()) break;
    // A step that does not bring the head's points closer (an outline that is not this fish's,
    // far from the linearization) is halved until it does, or the fit stops.
    const double before = meanSquaredDistance(src, Eigen::Matrix3d::Identity());
    bool taken = false;
    for (int halving = 0; halving < kStepHalvings && !taken; ++halving) {
      const Eigen::Vector3d d = std::ldexp(1.0, -halving) * delta;
      const Eigen::Rotation2Dd turn(d[2]);
      Eigen::Matrix3d step = Eigen::Matrix3d::Identity();
      step.topLeftCorner<2, 2>() = turn.toRotationMatrix();
      step.topRightCorner<2, 1>() = centroid - turn.toRotationMatrix() * centroid + d.head<2>();
      if (meanSquaredDistance(src, step) <= before) t = step * t, taken = true;
    }
    if (!taken || delta.norm() < 1e-10) break;
  }
  return t;
}

Registration registerPhoto(const Points& modelOutline, double bodyLengthMm, const Points& photoOutlineMm, const std::string& photo,
                           View view, const RegistrationOptions& o) {
  if (photoOutlineMm.size() < 20 || modelOutline.size() < 20 || !(bodyLengthMm > 0.0))
    throwInputError({photo, 0, 0}, fmt::format("{}: the fish's outline on the photo has too few points to register the model to it", photo));
  const Points samples = resampleClosed(photoOutlineMm, o.spacingMm);
  const ClosestOnOutline closest(resampleClosed(modelOutline, 0.5 * o.spacingMm));
  const Points model = resampleClosed(modelOutline, o.spacingMm);
  // The four starts are ranked on a quarter of the points; the best proper one is then fitted
  // on all of them, from the same start (where the full fit ends depends on its start: the
  // trimmed fit has more than one minimum), and so is the best mirrored one when it comes
  // near (otherwise its RMS is the coarse fit's).
  constexpr double kCoarseSpacing = 4.0;
  constexpr double kMirroredMargin = 1.5;  // a mirrored coarse RMS within this factor of the proper one's is refined
  const Points coarse = resampleClosed(photoOutlineMm, kCoarseSpacing * o.spacingMm);
  const Points& ranked = coarse.size() >= 20 ? coarse : samples;
  Fit coarseProper, coarseMirrored;
  Eigen::Matrix3d properStart, mirroredStart;
  for (const auto& [start, isMirrored] : starts(samples, model, bodyLengthMm)) {
    const Fit f = icp(ranked, closest, start, o);
    Fit& best = isMirrored ? coarseMirrored : coarseProper;
    if (f.rmsMm < best.rmsMm) best = f, (isMirrored ? mirroredStart : properStart) = start;
  }
  const Fit proper = icp(samples, closest, properStart, o);
  const Fit mirrored =
      coarseMirrored.rmsMm < kMirroredMargin * coarseProper.rmsMm ? icp(samples, closest, mirroredStart, o) : coarseMirrored;
  if (view == View::Dorsal && mirrored.rmsMm < o.mirrorMargin * proper.rmsMm)
    throwInputError({photo, 0, 0},
                    fmt::format("{}: the top photo shows the fish from below (it is mirrored): the model's dorsal outline fits "
                                "it mirrored with {:.3f} mm RMS, as taken with {:.3f} mm; the top photo must show the fish from "
                                "above, its right side up when the snout is on the left: flip the photo top to bottom",
                                photo, mirrored.rmsMm, proper.rmsMm));
  if (view == View::Lateral && mirrored.rmsMm < proper.rmsMm)
    throwInputError({photo, 0, 0},
                    fmt::format("{}: the photo shows the other side of the fish (it is mirrored): the model's outline fits it "
                                "mirrored with {:.3f} mm RMS, as taken with {:.3f} mm; the lateral photo must show the fish's "
                                "left side (its right side toward the grid): flip the photo left to right, or take the other one",
                                photo, mirrored.rmsMm, proper.rmsMm));
  Registration r;
  r.gridToBody = anchorOnHead(proper.gridToBody, samples, model, bodyLengthMm, o.anchorStartFraction, o.anchorEndFraction, view, o);
  r.scale = 1.0 / std::sqrt(std::abs(r.gridToBody.topLeftCorner<2, 2>().determinant()));
  r.rmsMm = proper.rmsMm;
  r.mirroredRmsMm = mirrored.rmsMm;
  for (const auto& p : photoOutlineMm) r.outlineBody.push_back(transform(r.gridToBody, p));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : r.outlineBody) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  r.photoLengthMm = (hi - lo) * r.scale;
  return r;
}

}  // namespace

Registration registerLateralPhoto(const Points& modelOutline, double bodyLengthMm, const Points& photoOutlineMm,
                                  const std::string& photo, const RegistrationOptions& o) {
  return registerPhoto(modelOutline, bodyLengthMm, photoOutlineMm, photo, View::Lateral, o);
}

Registration registerDorsalPhoto(const Points& modelOutline, double bodyLengthMm, const Points& photoOutlineMm,
                                 const std::string& photo, const RegistrationOptions& o) {
  return registerPhoto(modelOutline, bodyLengthMm, photoOutlineMm, photo, View::Dorsal, o);
}

}  // namespace bodymodel::photo
