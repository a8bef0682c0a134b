// Digitizing a real fish: rails and sections are cut from the archerfish mesh of
// ../shared/realdata the way a person with a stylus traces them (points every 1-4 mm,
// 0.2 mm noise, an arbitrary pose), then the curve model and the sweep rebuild the body and
// the result is measured against the real surface. Skips when ../shared/realdata is absent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "bodymodel/curve_model.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/sweep.hpp"

using namespace bodymodel;

namespace {

const std::filesystem::path kMesh = std::filesystem::path(BODYMODEL_SHARED_DIR) / "realdata" / "archerfish_finless.stl";

struct Triangle {
  Point3 a, b, c;
};

// The mesh in the body frame: the file has the body along +z (head at -z), dorsal +y, width x.
std::vector<Triangle> bodyFrameTriangles(const Mesh& mesh) {
  Point3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  auto toBody = [&](const Point3& p) { return Point3(p.z() - lo.z(), p.x() - 0.5 * (lo.x() + hi.x()), p.y() - 0.5 * (lo.y() + hi.y())); };
  std::vector<Triangle> out;
  for (const auto& f : mesh.faces) {
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 1; k + 1 < corners; ++k)
      out.push_back({toBody(mesh.vertices[f[0]]), toBody(mesh.vertices[f[k]]), toBody(mesh.vertices[f[k + 1]])});
  }
  return out;
}

// Closed loops where the plane n·p = d cuts the mesh (segments chained by shared edge points).
std::vector<std::vector<Point3>> planeCut(const std::vector<Triangle>& tris, const Point3& n, double d) {
  struct Key {
    long a, b;
    bool operator<(const Key& o) const { return a != o.a ? a < o.a : b < o.b; }
  };
  auto quant = [](const Point3& p) { return std::array<long, 3>{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)}; };
  std::map<std::array<long, 3>, int> vertexId;
  auto id = [&](const Point3& p) {
    auto [it, inserted] = vertexId.emplace(quant(p), static_cast<int>(vertexId.size()));
    return it->second;
  };
  std::map<Key, Point3> edgePoint;
  std::map<Key, std::vector<Key>> next;  // edge key -> neighbouring edge keys
  for (const auto& t : tris) {
    const Point3 v[3] = {t.a, t.b, t.c};
    const double s[3] = {n.dot(t.a) - d, n.dot(t.b) - d, n.dot(t.c) - d};
    std::vector<Key> hits;
    for (int e = 0; e < 3; ++e) {
      const int i = e, j = (e + 1) % 3;
      if ((s[i] < 0) == (s[j] < 0)) continue;
      const int ia = id(v[i]), ib = id(v[j]);
      const Key k{std::min(ia, ib), std::max(ia, ib)};
      edgePoint[k] = v[i] + (s[i] / (s[i] - s[j])) * (v[j] - v[i]);
      hits.push_back(k);
    }
    if (hits.size() == 2) {
      next[hits[0]].push_back(hits[1]);
      next[hits[1]].push_back(hits[0]);
    }
  }
  std::vector<std::vector<Point3>> loops;
  std::map<Key, bool> used;
  for (const auto& [start, unused] : next) {
    if (used[start]) continue;
    std::vector<Point3> loop;
    Key previous = start, current = start;
    used[start] = true;
    loop.push_back(edgePoint[start]);
    for (;;) {
      const auto& options = next[current];
      auto same = [](const Key& x, const Key& y) { return !(x < y) && !(y < x); };
      const Key step = options.size() > 1 && same(options[0], previous) ? options[1] : options[0];
      if (used[step]) break;
      used[step] = true;
      loop.push_back(edgePoint[step]);
      previous = current;
      current = step;
    }
    if (loop.size() > 8) loops.push_back(loop);
  }
  return loops;
}

// Points along a polyline every 1-4 mm (a person's stylus), from `from` to `to` of its arc.
std::vector<Point3> trace(const std::vector<Point3>& poly, bool closed, std::mt19937_64& rng) {
  std::vector<double> s(1, 0.0);
  const std::size_t n = poly.size() + (closed ? 1 : 0);
  for (std::size_t i = 1; i < n; ++i) s.push_back(s.back() + (poly[i % poly.size()] - poly[i - 1]).norm());
  std::uniform_real_distribution<double> step(1.0, 4.0);
  std::vector<Point3> out;
  const double end = closed ? s.back() - 1.0 : s.back();
  for (double a = 0.0; a <= end; a += step(rng)) {
    const std::size_t i = std::min<std::size_t>(std::upper_bound(s.begin(), s.end(), a) - s.begin(), s.size() - 1);
    const double f = (a - s[i - 1]) / std::max(s[i] - s[i - 1], 1e-12);
    out.push_back(poly[(i - 1) % poly.size()] + f * (poly[i % poly.size()] - poly[(i - 1) % poly.size()]));
  }
  if (!closed) out.push_back(poly.back());
  return out;
}

double pointTriangleDistance(const Point3& p, const Triangle& t) {
  // Ericson's closest point on a triangle.
  const Point3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Point3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (t.a + d1 / (d1 - d3) * ab)).norm();
  const Point3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (t.a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (t.a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace

TEST(RealData, DigitizedArcherfishIsRebuiltCloseToItsRealSurface) {
  if (!std::filesystem::exists(kMesh)) GTEST_SKIP() << kMesh << " is absent";
  const std::vector<Triangle> tris = bodyFrameTriangles(readMesh(kMesh));
  double length = 0;
  for (const auto& t : tris) length = std::max({length, t.a.x(), t.b.x(), t.c.x()});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.2 / std::sqrt(3.0));
  const Eigen::Isometry3d pose = Eigen::Translation3d(310, -40, 95) * Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized());

  DigitizedSession session;
  std::size_t line = 1;
  auto add = [&](const std::string& name, const std::vector<Point3>& pts) {
    DigitizedCurve c;
    c.name = name;
    c.role = roleFromName(name);
    c.source = {"archerfish.txt", line++, 0};
    for (const Point3& p : pts)
      c.points.push_back({pose * (p + Point3(noise(rng), noise(rng), noise(rng))), Point3::Zero(), {"archerfish.txt", line++, 0}});
    ++line;
    session.curves.push_back(std::move(c));
  };
  // Rails: the mid-sagittal outline (y = 0), split at the snout and tail into its upper and lower halves.
  const auto outlines = planeCut(tris, Point3::UnitY(), 0.0);
  ASSERT_FALSE(outlines.empty());
  const auto& outline = *std::max_element(outlines.begin(), outlines.end(), [](auto& a, auto& b) { return a.size() < b.size(); });
  const auto snout = std::min_element(outline.begin(), outline.end(), [](auto& a, auto& b) { return a.x() < b.x(); }) - outline.begin();
  std::vector<Point3> loop(outline.begin() + snout, outline.end());
  loop.insert(loop.end(), outline.begin(), outline.begin() + snout);
  const auto tail = std::max_element(loop.begin(), loop.end(), [](auto& a, auto& b) { return a.x() < b.x(); }) - loop.begin();
  std::vector<Point3> first(loop.begin(), loop.begin() + tail + 1), second(loop.begin() + tail, loop.end());
  second.push_back(loop.front());
  std::reverse(second.begin(), second.end());
  const bool firstIsDorsal = first[first.size() / 2].z() > second[second.size() / 2].z();
  add("dorsal rail", trace(firstIsDorsal ? first : second, false, rng));
  add("ventral rail", trace(firstIsDorsal ? second : first, false, rng));
  // 15 sections, denser toward the head, from 4 % to 85 % of the length.
  for (int k = 0; k < 15; ++k) {
    const double t = k / 14.0;
    const double x = length * (0.04 + 0.81 * (0.6 * t + 0.4 * t * t));
    const auto cuts = planeCut(tris, Point3::UnitX(), x);
    ASSERT_FALSE(cuts.empty()) << x;
    const auto& ring = *std::max_element(cuts.begin(), cuts.end(), [](auto& a, auto& b) { return a.size() < b.size(); });
    // start near the dorsal edge, as a person does
    const auto top = std::max_element(ring.begin(), ring.end(), [](auto& a, auto& b) { return a.z() < b.z(); }) - ring.begin();
    std::vector<Point3> fromTop(ring.begin() + top, ring.end());
    fromTop.insert(fromTop.end(), ring.begin(), ring.begin() + top);
    add("section " + std::to_string(k + 1), trace(fromTop, true, rng));
  }

  const CurveSet curves = buildCurveSet(session);
  EXPECT_EQ(curves.sections.size(), 15u);
  EXPECT_NEAR(curves.bodyLengthMm, length, 1.0);
  const BodySurface body = sweepSurface(curves);
  const Eigen::Isometry3d oursToMesh = pose.inverse() * curves.digitizerToBody.inverse();

  // Surface samples against the real mesh.
  double sum = 0, worst = 0;
  int count = 0;
  for (int j = 1; j < 120; ++j)
    for (int i = 0; i < 48; ++i) {
      const gp_Pnt q = body.surface->Value(i / 48.0, j / 120.0);
      const Point3 p = oursToMesh * Point3(q.X(), q.Y(), q.Z());
      double d = 1e300;
      for (const auto& t : tris) d = std::min(d, pointTriangleDistance(p, t));
      sum += d * d;
      worst = std::max(worst, d);
      ++count;
    }
  const double rms = std::sqrt(sum / count);
  // Real mesh vertices against the surface.
  const SurfaceDistance distance(*body.surface);
  double sum2 = 0, worst2 = 0;
  int count2 = 0;
  for (const auto& t : tris) {
    const double d = distance(oursToMesh.inverse() * t.a);
    sum2 += d * d;
    worst2 = std::max(worst2, d);
    ++count2;
  }
  const double rms2 = std::sqrt(sum2 / count2);
  std::printf("archerfish %.1f mm: surface->mesh rms %.3f max %.3f; mesh->surface rms %.3f max %.3f; raw rms %.3f\n", length, rms, worst,
              rms2, worst2, body.raw.rmsMm);
  RecordProperty("surface_to_mesh_rms_mm", std::to_string(rms));
  // A real, finless body with fin stubs and a pointed tail: within a few tenths of a millimetre.
  EXPECT_LE(rms, 0.3);
  EXPECT_LE(rms2, 0.3);
  EXPECT_LE(body.raw.rmsMm, 0.25);
}
