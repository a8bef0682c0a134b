// The truth body against its specification: length, rails meeting at the tips, height profile,
// blunt head, section shape (not elliptical, asymmetric, constant outside [3, 105] mm), the
// grid mesh numbering and orientation, and the distance function.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "bodymodel/simulate/parametric_body.hpp"

using namespace bodymodel;

namespace {
const ParametricBody& body() {
  static const ParametricBody b;
  return b;
}

// Area of the truth section at x (shoelace over a dense planar ring).
double sectionArea(double x) {
  const std::vector<Point3> ring = body().section(x, 2000);
  double area = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point3& a = ring[i];
    const Point3& b = ring[(i + 1) % ring.size()];
    area += a.y() * b.z() - b.y() * a.z();
  }
  return std::abs(0.5 * area);
}
}  // namespace

TEST(ParametricBody, IsAlbifronsLengthWithRailsMeetingAtBothTips) {
  EXPECT_DOUBLE_EQ(body().length(), 190.0);
  EXPECT_NEAR(body().dorsalZ(0.0), 0.0, 1e-12);
  EXPECT_NEAR(body().ventralZ(0.0), 0.0, 1e-12);
  EXPECT_NEAR(body().dorsalZ(190.0), 0.0, 1e-12);
  EXPECT_NEAR(body().ventralZ(190.0), 0.0, 1e-12);
  for (double u : {0.0, 0.13, 0.5, 0.77}) {
    EXPECT_LT(body().truthPoint(u, 0.0).norm(), 1e-12);
    EXPECT_LT((body().truthPoint(u, 1.0) - Point3(190, 0, 0)).norm(), 1e-12);
  }
  for (double x = 0.05; x < 189.95; x += 0.37) {
    EXPECT_GT(body().dorsalZ(x), 0.0) << x;
    EXPECT_LT(body().ventralZ(x), 0.0) << x;
    EXPECT_GT(-body().ventralZ(x), body().dorsalZ(x)) << "ventral deeper than dorsal at x = " << x;
  }
}

TEST(ParametricBody, HeightPeaksAt28mmNear30PercentAndTapersToAThinTail) {
  double best = 0.0, bestX = 0.0;
  for (double x = 0.0; x <= 190.0; x += 0.05)
    if (body().height(x) > best) best = body().height(x), bestX = x;
  EXPECT_NEAR(best, 28.0, 0.01);
  EXPECT_NEAR(bestX / 190.0, 0.30, 0.02);
  EXPECT_GT(body().height(186.0), 0.5);  // the tail filament is about 1 mm high ...
  EXPECT_LT(body().height(186.0), 2.0);
  EXPECT_LT(body().height(189.9), 0.3);  // ... and closes at the tip
  for (double x = 60.0; x < 190.0; x += 1.0) EXPECT_LT(body().height(x + 1.0), body().height(x)) << x;
}

TEST(ParametricBody, HeadIsBluntBothRailsLeaveTheSnoutAlmostVertically) {
  // h ~ sqrt(x) near the snout: h(x)/sqrt(x) is nearly constant over two decades.
  const double r1 = body().height(0.001) / std::sqrt(0.001), r2 = body().height(0.1) / std::sqrt(0.1);
  EXPECT_NEAR(r1 / r2, 1.0, 0.02);
  const double dx = 1e-4;
  EXPECT_GT(body().dorsalZ(dx) / dx, 50.0);
  EXPECT_LT(body().ventralZ(dx) / dx, -50.0);
}

TEST(ParametricBody, SectionsAreNeitherEllipticalNorSymmetricAndAbout6mmHalfWide) {
  double halfWidth = 0.0;
  for (double x = 0.0; x <= 190.0; x += 0.5)
    for (int j = 0; j < 360; ++j) halfWidth = std::max(halfWidth, body().pointAtX(x, j * M_PI / 180.0).y());
  EXPECT_GT(halfWidth, 5.5);
  EXPECT_LT(halfWidth, 6.5);
  for (double x : {3.0, 57.0, 120.0}) {
    // An ellipse through both rails has η/sqrt(w(1−w)) constant; ours varies a lot.
    double lo = 1e9, hi = 0.0;
    for (int j = 1; j < 180; ++j) {
      const Eigen::Vector2d n = body().normalizedSection(x, j * M_PI / 180.0);
      const double ratio = n.x() / std::sqrt(n.y() * (1.0 - n.y()));
      lo = std::min(lo, ratio), hi = std::max(hi, ratio);
    }
    EXPECT_GT(hi / lo, 1.2) << "section at x = " << x << " is too close to an ellipse";
    // Rounder dorsally, keeled ventrally: wider at w = 0.75 than at w = 0.25.
    const double upper = body().normalizedSection(x, M_PI / 3).x(), lower = body().normalizedSection(x, 2 * M_PI / 3).x();
    EXPECT_GT(upper, 1.1 * lower) << x;
  }
}

TEST(ParametricBody, SectionsStartOnTheDorsalRailAndGoRight) {
  for (double x : {2.0, 40.0, 150.0}) {
    EXPECT_LT((body().pointAtX(x, 0.0) - body().dorsalRail(x)).norm(), 1e-12);
    EXPECT_LT((body().pointAtX(x, M_PI) - body().ventralRail(x)).norm(), 1e-9);
    EXPECT_GT(body().truthPoint(0.1, body().vAtX(x)).y(), 0.0);
    EXPECT_LT(body().truthPoint(0.9, body().vAtX(x)).y(), 0.0);
    EXPECT_NEAR(body().xAtV(body().vAtX(x)), x, 1e-9);
  }
}

TEST(ParametricBody, NormalizedShapeIsConstantOutside3To105mmAndC2AtTheEnds) {
  for (int j = 0; j < 24; ++j) {
    const double t = 2 * M_PI * j / 24;
    const Eigen::Vector2d head = body().normalizedSection(3.0, t), trunk = body().normalizedSection(105.0, t);
    for (double x : {0.0, 0.5, 1.7, 2.999}) EXPECT_LT((body().normalizedSection(x, t) - head).norm(), 1e-12) << x;
    for (double x : {105.001, 120.0, 160.0, 189.0}) EXPECT_LT((body().normalizedSection(x, t) - trunk).norm(), 1e-12) << x;
  }
  // It does change in between ...
  EXPECT_GT(std::abs(body().shapeAt(3.0).halfWidthRatio - body().shapeAt(105.0).halfWidthRatio), 0.05);
  // ... and leaves the constant parts like δ³ (value, slope and curvature continuous).
  for (double x0 : {3.0, 105.0}) {
    const double sign = x0 < 50 ? 1.0 : -1.0;
    auto change = [&](double d) {
      return std::abs(body().shapeAt(x0 + sign * d).halfWidthRatio - body().shapeAt(x0).halfWidthRatio);
    };
    const double ratio = change(1.0) / change(0.5);
    EXPECT_GT(ratio, 6.0) << x0;
    EXPECT_LT(ratio, 9.0) << x0;
  }
}

TEST(ParametricBody, MeshFollowsTheGridNumberingAndEnclosesTheBodyVolume) {
  const int L = 200, A = 48;
  const Mesh mesh = body().mesh(L, A);
  ASSERT_EQ(mesh.vertices.size(), static_cast<std::size_t>((L - 1) * A + 2));
  ASSERT_EQ(mesh.faces.size(), static_cast<std::size_t>(L * A));
  EXPECT_LT(mesh.vertices.front().norm(), 1e-12);
  EXPECT_LT((mesh.vertices.back() - Point3(190, 0, 0)).norm(), 1e-12);
  // Ring 0 starts on the dorsal rail and goes toward +y.
  EXPECT_NEAR(mesh.vertices[1].y(), 0.0, 1e-12);
  EXPECT_GT(mesh.vertices[1].z(), 0.0);
  EXPECT_GT(mesh.vertices[2].y(), 0.0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const bool pole = f < static_cast<std::size_t>(A) || f >= static_cast<std::size_t>((L - 1) * A);
    EXPECT_EQ(Mesh::isTriangle(mesh.faces[f]), pole) << f;
  }
  // Signed volume (divergence theorem) is positive (faces point outward) and matches the
  // integral of the section areas.
  double volume = 0.0;
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    volume += mesh.vertices[a].dot(mesh.vertices[b].cross(mesh.vertices[c])) / 6.0;
  };
  for (const auto& f : mesh.faces) {
    tri(f[0], f[1], f[2]);
    if (!Mesh::isTriangle(f)) tri(f[0], f[2], f[3]);
  }
  double integral = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {  // midpoint rule in v (x = x(v) is cosine-spaced)
    const double v = (i + 0.5) / n;
    const double dxdv = 190.0 * 0.5 * M_PI * std::sin(M_PI * v);
    integral += sectionArea(body().xAtV(v)) * dxdv / n;
  }
  EXPECT_GT(volume, 0.0);
  EXPECT_NEAR(volume / integral, 1.0, 0.005);
}

TEST(ParametricBody, DistanceToIsTheOffsetAlongTheNormal) {
  for (double x : {1.0, 20.0, 57.0, 140.0}) {
    for (double t : {0.3, 1.9, 3.5, 5.2}) {
      const double h = 1e-5;
      const Point3 p = body().pointAtX(x, t);
      const Point3 dx = (body().pointAtX(x + h, t) - body().pointAtX(x - h, t)) / (2 * h);
      const Point3 dt = (body().pointAtX(x, t + h) - body().pointAtX(x, t - h)) / (2 * h);
      const Point3 normal = dt.cross(dx).normalized();
      EXPECT_NEAR(body().distanceTo(p), 0.0, 1e-6);
      EXPECT_NEAR(body().distanceTo(p + 0.3 * normal), 0.3, 2e-3) << x << " " << t;
      EXPECT_NEAR(body().distanceTo(p - 0.3 * normal), 0.3, 2e-3) << x << " " << t;
    }
  }
}
