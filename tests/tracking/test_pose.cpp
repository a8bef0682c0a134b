// The 8-DOF pose against analytic expectations (docs/tracking.md), on the sample's low and
// high meshes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <utility>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/cubic_spline.hpp"
#include "bodymodel/tracking/pose.hpp"
#include "tracking/sample_model.hpp"

namespace bodymodel::tracking {
namespace {

using sample::highModel;
using sample::lowModel;
using Vector3 = Eigen::Vector3d;

double maxMove(const std::vector<Vector3>& a, const std::vector<Vector3>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

// The posed midline: each ring's rest centroid carried by its ring's motion. The ring motion
// is rigid, so the posed centroid is the ring's rest centroid moved like the ring's nodes: found
// from three nodes of the ring by the affine map rest → posed.
std::vector<Vector3> posedMidline(const TrackingModel& m, const std::vector<Vector3>& posed) {
  std::vector<Vector3> mid;
  mid.push_back(posed.front());
  const int A = m.grid.around;
  for (int k = 1; k < m.grid.stations; ++k) {
    const std::size_t first = static_cast<std::size_t>(1 + (k - 1) * A);
    // The rigid motion (R, t) of the ring from its nodes (least squares: Kabsch).
    Vector3 cr = Vector3::Zero(), cp = Vector3::Zero();
    for (int i = 0; i < A; ++i) {
      cr += m.rest.vertices[first + i];
      cp += posed[first + i];
    }
    cr /= A;
    cp /= A;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int i = 0; i < A; ++i) h += (m.rest.vertices[first + i] - cr) * (posed[first + i] - cp).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d r = svd.matrixV() * svd.matrixU().transpose();
    mid.push_back(cp + r * (m.midline[static_cast<std::size_t>(k)] - cr));
  }
  mid.push_back(posed.back());
  return mid;
}

double polylineLength(const std::vector<Vector3>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// Unit normal of a ring's plane (its vector area; the grid's ring order, dorsal toward the
// right, makes it point toward the snout).
Vector3 ringNormal(const TrackingModel& m, const std::vector<Vector3>& v, int k) {
  const int A = m.grid.around;
  const std::size_t first = static_cast<std::size_t>(1 + (k - 1) * A);
  Vector3 n = Vector3::Zero();
  for (int i = 0; i < A; ++i) n += v[first + i].cross(v[first + (i + 1) % A]);  // vector area of the ring polygon
  return n.normalized();
}

double angleDeg(const Vector3& a, const Vector3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

TEST(Pose, ZeroDofGivesTheRestMeshExactly) {
  for (const TrackingModel* m : {&lowModel(), &highModel()}) {
    const auto posed = poseVertices(*m, {});
    ASSERT_EQ(posed.size(), m->rest.vertices.size());
    for (std::size_t i = 0; i < posed.size(); ++i) EXPECT_EQ(posed[i], m->rest.vertices[i]) << i;
  }
}

TEST(Pose, XyzTranslateTheSnout) {
  const TrackingModel& m = lowModel();
  Dof d;
  d.x = 12.5;
  d.y = -3.25;
  d.z = 40;
  const auto posed = poseVertices(m, d);
  for (std::size_t i = 0; i < posed.size(); ++i)
    EXPECT_LT((posed[i] - m.rest.vertices[i] - Vector3(12.5, -3.25, 40)).norm(), 1e-12) << i;
}

TEST(Pose, Yaw90SwingsTheBodyFromPlusXOntoPlusY) {
  const TrackingModel& m = lowModel();
  Dof d;
  d.yawDeg = 90;
  d.x = 5;  // about the snout, then to (5, 0, 0)
  const auto posed = poseVertices(m, d);
  for (std::size_t i = 0; i < posed.size(); ++i) {
    const Vector3& r = m.rest.vertices[i];
    EXPECT_LT((posed[i] - Vector3(5 - r.y(), r.x(), r.z())).norm(), 1e-9) << i;
  }
  // The tail tip, at +x at rest, is now at +y.
  EXPECT_NEAR(posed.back().y(), m.lengthMm, 1e-9);
}

TEST(Pose, PitchAndRollFollowTheRightHandRuleAndComposeAsRzRyRx) {
  const TrackingModel& m = lowModel();
  Dof d;
  d.yawDeg = 30;
  d.pitchDeg = -20;
  d.rollDeg = 45;
  constexpr double k = std::numbers::pi / 180;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(30 * k, Vector3::UnitZ()) * Eigen::AngleAxisd(-20 * k, Vector3::UnitY()) *
                             Eigen::AngleAxisd(45 * k, Vector3::UnitX()))
                                .toRotationMatrix();
  const auto posed = poseVertices(m, d);
  for (std::size_t i = 0; i < posed.size(); ++i) EXPECT_LT((posed[i] - r * m.rest.vertices[i]).norm(), 1e-9);
  // Positive pitch puts the tail down (+z toward +x means +x toward −z).
  Dof pitch;
  pitch.pitchDeg = 10;
  EXPECT_LT(poseVertices(m, pitch).back().z(), -0.1 * m.lengthMm);
}

void checkBend(const TrackingModel& m, double lateral, double dv) {
  SCOPED_TRACE(::testing::Message() << m.grid.stations << "x" << m.grid.around << " lateral " << lateral << " dv " << dv);
  Dof d;
  d.lateralMm = lateral;
  d.dvMm = dv;
  const auto posed = poseVertices(m, d);
  // The tail tip moves by exactly (lateral, dv) sideways, and forward to keep the length.
  const Vector3 tip = posed.back() - m.rest.vertices.back();
  EXPECT_NEAR(tip.y(), lateral, 1e-9);
  EXPECT_NEAR(tip.z(), dv, 1e-9);
  EXPECT_LE(tip.x(), 0.0);
  // The rigid anterior body does not move: every ring at or forward of the rigid length,
  // and every node forward of it that belongs to such a ring.
  int rigidRings = 0;
  for (std::size_t i = 0; i < posed.size(); ++i) {
    if (m.stationMm(m.ringOf(i)) > m.rigidLengthMm) continue;
    EXPECT_LT((posed[i] - m.rest.vertices[i]).norm(), 1e-9) << "node " << i;
    if (m.rest.vertices[i].x() < m.rigidLengthMm) ++rigidRings;
  }
  EXPECT_GT(rigidRings, 0);
  // Every node forward of the rigid length is unmoved (on the sample no ring straddles it).
  for (std::size_t i = 0; i < posed.size(); ++i)
    if (m.rest.vertices[i].x() < m.rigidLengthMm) {
      EXPECT_LT((posed[i] - m.rest.vertices[i]).norm(), 1e-9) << i;
    }
  // Midline length within 0.5 %; rings stay perpendicular to it within 1°.
  const auto restMid = m.midline, bentMid = posedMidline(m, posed);
  EXPECT_NEAR(polylineLength(bentMid) / polylineLength(restMid), 1.0, 0.005);
  for (int k = 2; k + 1 < m.grid.stations; ++k) {
    const std::size_t s = static_cast<std::size_t>(k);
    const Vector3 restTangent = (restMid[s + 1] - restMid[s - 1]).normalized();
    const Vector3 bentTangent = (bentMid[s + 1] - bentMid[s - 1]).normalized();
    const double restAngle = angleDeg(ringNormal(m, m.rest.vertices, k), restTangent);
    const double bentAngle = angleDeg(ringNormal(m, posed, k), bentTangent);
    EXPECT_LT(std::abs(bentAngle - restAngle), 1.0) << "ring " << k;
  }
  // The bend does move the tail half.
  EXPECT_GT(maxMove(posed, m.rest.vertices), std::hypot(lateral, dv) * 0.99);
}

TEST(Pose, LateralBendMovesTheTailTipAlongYAndLeavesTheRigidBody) {
  for (const TrackingModel* m : {&lowModel(), &highModel()})
    for (double d : {1.0, -10.0, 40.0}) checkBend(*m, d, 0.0);
}

TEST(Pose, DorsoVentralBendMovesTheTailTipAlongZAndLeavesTheRigidBody) {
  for (const TrackingModel* m : {&lowModel(), &highModel()})
    for (double d : {2.0, -25.0}) checkBend(*m, 0.0, d);
}

TEST(Pose, BothBendsAtOnceMoveTheTailTipByBoth) {
  checkBend(lowModel(), 20.0, -15.0);
  checkBend(highModel(), -30.0, 30.0);
}

// A body of revolution about the x axis (a prolate spheroid, 200 mm long, 30 mm across), in
// the grid mesh's layout: its midline is the x axis and its rings are perpendicular to it at
// rest, exactly. A bend must keep them perpendicular to the bent midline.
TrackingModel spheroidModel(int stations, int around) {
  constexpr double kLength = 200, kRadius = 15;
  Mesh mesh;
  mesh.vertices.push_back(Vector3::Zero());
  for (int k = 1; k < stations; ++k) {
    const double x = kLength * k / stations, r = kRadius * std::sqrt(1 - std::pow(2 * x / kLength - 1, 2));
    for (int i = 0; i < around; ++i) {
      const double a = 2 * std::numbers::pi * i / around;  // from dorsal (+z) toward the right (+y)
      mesh.vertices.push_back({x, r * std::sin(a), r * std::cos(a)});
    }
  }
  mesh.vertices.push_back({kLength, 0, 0});
  using Index = std::uint32_t;
  const auto ring = [around](int k, int i) { return static_cast<Index>(1 + (k - 1) * around + i % around); };
  const Index tail = static_cast<Index>(mesh.vertices.size() - 1);
  for (int i = 0; i < around; ++i) mesh.faces.push_back({0, ring(1, i), ring(1, i + 1), Mesh::kNone});
  for (int k = 1; k + 1 < stations; ++k)
    for (int i = 0; i < around; ++i) mesh.faces.push_back({ring(k, i), ring(k + 1, i), ring(k + 1, i + 1), ring(k, i + 1)});
  for (int i = 0; i < around; ++i) mesh.faces.push_back({ring(stations - 1, i), tail, ring(stations - 1, i + 1), Mesh::kNone});
  return makeTrackingModel(std::move(mesh), {stations, around, StationSpacing::ArcLength});
}

// The angle between the ring's plane normal and a direction, either way round, degrees.
double tiltDeg(const Vector3& ringNormal, const Vector3& direction) {
  const double a = angleDeg(ringNormal, direction);
  return std::min(a, 180.0 - a);
}

TEST(Pose, OnABodyOfRevolutionBentRingsStayPerpendicularToTheBentMidline) {
  for (const auto& [stations, around] : {std::pair{15, 6}, std::pair{70, 22}}) {
    const TrackingModel m = spheroidModel(stations, around);
    // At rest the midline is the x axis, and every ring is perpendicular to it.
    for (int k = 1; k < stations; ++k) {
      EXPECT_LT(m.midline[static_cast<std::size_t>(k)].tail<2>().norm(), 1e-9) << k;
      EXPECT_LT(tiltDeg(ringNormal(m, m.rest.vertices, k), Vector3::UnitX()), 1e-6) << k;
    }
    for (const auto& [lateral, dv] : {std::pair{40.0, 0.0}, std::pair{0.0, -60.0}, std::pair{-50.0, 50.0}}) {
      SCOPED_TRACE(::testing::Message() << stations << "x" << around << " lateral " << lateral << " dv " << dv);
      Dof d;
      d.lateralMm = lateral;
      d.dvMm = dv;
      const auto posed = poseVertices(m, d);
      const auto mid = posedMidline(m, posed);
      EXPECT_NEAR(polylineLength(mid) / polylineLength(m.midline), 1.0, 0.005);
      // The bent midline's tangent at each ring: the slope of a cubic spline through the posed
      // centroids by chord length (on 15 stations a central difference is itself off by ~1°).
      std::vector<double> chord{0.0};
      Eigen::MatrixXd points(static_cast<Eigen::Index>(mid.size()), 3);
      for (std::size_t i = 0; i < mid.size(); ++i) {
        if (i > 0) chord.push_back(chord.back() + (mid[i] - mid[i - 1]).norm());
        points.row(static_cast<Eigen::Index>(i)) = mid[i].transpose();
      }
      const CubicSpline midline(chord, points);
      double worst = 0;
      for (int k = 1; k < stations; ++k) {
        const Vector3 tangent = midline.slopes().row(k).transpose().normalized();
        worst = std::max(worst, tiltDeg(ringNormal(m, posed, k), tangent));
      }
      EXPECT_LT(worst, 1.0);
      EXPECT_GT(maxMove(posed, m.rest.vertices), std::hypot(lateral, dv) * 0.99);
    }
  }
}

TEST(Pose, BendsComeBeforeTheRotation) {
  const TrackingModel& m = lowModel();
  Dof d;
  d.lateralMm = 20;
  d.yawDeg = 90;
  const auto posed = poseVertices(m, d);
  // The tail tip: bent toward +y, then turned by 90° about z: +y goes to −x.
  const Vector3 tip = m.rest.vertices.back();
  EXPECT_NEAR(posed.back().x(), -(tip.y() + 20), 1e-9);
}

TEST(Pose, ScaleBy1Point1GivesABody10PercentLonger) {
  const TrackingModel& m = lowModel();
  const auto posed = poseVertices(m, {}, uniformScale(1.1));
  const double restLength = m.rest.vertices.back().x() - m.rest.vertices.front().x();
  EXPECT_NEAR((posed.back().x() - posed.front().x()) / restLength, 1.1, 1e-12);
  // Per axis: only the height changes.
  Scale height;
  height.height = 2;
  const auto tall = poseVertices(m, {}, height);
  for (std::size_t i = 0; i < tall.size(); ++i) {
    EXPECT_DOUBLE_EQ(tall[i].x(), m.rest.vertices[i].x());
    EXPECT_DOUBLE_EQ(tall[i].z(), 2 * m.rest.vertices[i].z());
  }
  // A scaled body bends the same way: the tail tip still moves by exactly lateral.
  Dof d;
  d.lateralMm = 15;
  const auto bent = poseVertices(m, d, uniformScale(1.1));
  EXPECT_NEAR(bent.back().y() - posed.back().y(), 15, 1e-9);
}

TEST(Pose, BatchGivesTheSameNumbersAsOneFieldAtATime) {
  const TrackingModel& m = highModel();
  DofMatrix dof(3, kDofCount);
  dof << 1, 2, 3, 10, -5, 20, 12, -4,  //
      0, 0, 0, 0, 0, 0, 0, 0,          //
      -50, 7, 0.5, -170, 30, 0, -40, 33;
  const std::vector<double> all = poseFields(m, dof, uniformScale(0.9));
  ASSERT_EQ(all.size(), 3 * 3 * m.nodeCount());
  for (int f = 0; f < 3; ++f) {
    const auto one = poseVertices(m, dofFromRow(dof.row(f)), uniformScale(0.9));
    for (std::size_t i = 0; i < one.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(all[(static_cast<std::size_t>(f) * m.nodeCount() + i) * 3 + c], one[i][c]);
  }
}

TEST(Pose, BadDofScaleAndBendsAreInputErrors) {
  const TrackingModel& m = lowModel();
  Dof nan;
  nan.yawDeg = std::nan("");
  EXPECT_THROW(poseVertices(m, nan), Error);
  EXPECT_THROW(poseVertices(m, {}, uniformScale(0)), Error);
  Dof far;
  far.lateralMm = m.lengthMm;  // farther than the bending part is long
  try {
    poseVertices(m, far);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("bending part"), std::string::npos) << e.what();
  }
}

TEST(Pose, AMeshWithoutTheGridsLayoutIsRefused) {
  Mesh mesh = lowModel().rest;
  EXPECT_THROW(makeTrackingModel(mesh, {16, 6}), Error);
  mesh.vertices.pop_back();
  EXPECT_THROW(makeTrackingModel(mesh, {15, 6}), Error);
  EXPECT_THROW(makeTrackingModel(lowModel().rest, {15, 6}, 1.0), Error);
}

TEST(Pose, TheMidlineIsTheSectionCentroidsAndStationsIncrease) {
  const TrackingModel& m = lowModel();
  ASSERT_EQ(m.midline.size(), 16u);
  for (std::size_t k = 1; k < m.midline.size(); ++k) EXPECT_GT(m.midline[k].x(), m.midline[k - 1].x());
  // The polygon centroid of a 6-node ring is close to the surface section's centroid.
  const TrackingModel fromRings = makeTrackingModel(m.rest, m.grid);
  for (std::size_t k = 1; k + 1 < m.midline.size(); ++k) EXPECT_LT((fromRings.midline[k] - m.midline[k]).norm(), 1.5) << k;
  EXPECT_DOUBLE_EQ(m.rigidLengthMm, 0.4 * m.lengthMm);
  // With 22 nodes around, the ring polygon's centroid is the section's within 0.05 mm (y, z).
  const TrackingModel& h = highModel();
  const TrackingModel highRings = makeTrackingModel(h.rest, h.grid);
  for (std::size_t k = 1; k + 1 < h.midline.size(); ++k)
    EXPECT_LT((highRings.midline[k] - h.midline[k]).tail<2>().norm(), 0.05) << k;
}

}  // namespace
}  // namespace bodymodel::tracking
