// The adaptive print mesh, checked against analytic spheroids and an independent
// point-to-surface projection on a fitted fish-like surface.
#include <gtest/gtest.h>

#include <GeomAPI_ProjectPointOnSurf.hxx>

#include <cmath>

#include "bodymodel/error.hpp"
#include "bodymodel/print_mesh.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "tess_test_surfaces.hpp"

namespace bodymodel {
namespace {

using test::distanceToSpheroid;
using test::makeSpheroid;

constexpr double kA = 95.0, kB = 12.0;

// Largest exact distance to the spheroid over a barycentric lattice of `n` steps per side
// in every triangle (vertices, edges and interior).
double maxDistanceToSpheroid(const Mesh& mesh, int n, std::size_t stride = 1) {
  double worst = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); f += stride) {
    const auto& face = mesh.faces[f];
    const Eigen::Vector3d &a = mesh.vertices[face[0]], &b = mesh.vertices[face[1]], &c = mesh.vertices[face[2]];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double l1 = double(i) / n, l2 = double(j) / n;
        worst = std::max(worst, distanceToSpheroid((1 - l1 - l2) * a + l1 * b + l2 * c, kA, kB));
      }
  }
  return worst;
}

void expectClosedValidTriangles(const Mesh& mesh) {
  const auto edges = test::checkEdges(mesh);
  EXPECT_EQ(edges.boundaryOrNonManifold, 0u) << "every edge shared by exactly 2 triangles";
  EXPECT_EQ(edges.misoriented, 0u);
  EXPECT_EQ(test::connectedParts(mesh), 1u);
  // Euler characteristic of a sphere: V − E + F = 2.
  EXPECT_EQ(static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges.edges) + static_cast<long>(mesh.faces.size()), 2);
  double minArea = 1e300;
  for (const auto& f : mesh.faces) {
    ASSERT_TRUE(Mesh::isTriangle(f));
    ASSERT_TRUE(f[0] != f[1] && f[1] != f[2] && f[0] != f[2]);
    const auto& p = mesh.vertices;
    minArea = std::min(minArea, 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm());
  }
  EXPECT_GT(minArea, 1e-10) << "no degenerate triangles";
  EXPECT_GT(signedVolume(mesh), 0.0) << "oriented outward";
}

TEST(PrintMesh, CoarseToleranceHoldsOnDenseExactSamples) {
  const auto s = makeSpheroid(kA, kB, kB);
  for (double tol : {0.1, 0.02}) {
    const PrintMesh pm = makePrintMesh(*s, {tol, {}});
    SCOPED_TRACE(tol);
    expectClosedValidTriangles(pm.mesh);
    EXPECT_EQ(pm.triangles, pm.mesh.faces.size());
    EXPECT_EQ(pm.vertices, pm.mesh.vertices.size());
    EXPECT_LE(pm.max_chord_mm, tol);
    const double exact = maxDistanceToSpheroid(pm.mesh, 8);
    EXPECT_LE(exact, tol);
    // The reported chord is a real measurement, not the tolerance echoed back.
    EXPECT_NEAR(pm.max_chord_mm, exact, 0.25 * tol);
  }
}

TEST(PrintMesh, LayerToleranceOnTheSpheroid) {
  const auto s = makeSpheroid(kA, kB, kB);
  const PrintMesh pm = makePrintMesh(*s, {});
  expectClosedValidTriangles(pm.mesh);
  EXPECT_LE(pm.max_chord_mm, 0.0042);
  EXPECT_LE(maxDistanceToSpheroid(pm.mesh, 3), 0.0042);
  const double volume = 4.0 / 3.0 * M_PI * kA * kB * kB, area = test::spheroidArea(kA, kB);
  EXPECT_NEAR(signedVolume(pm.mesh), volume, 0.0042 * area);
  EXPECT_NEAR(test::meshArea(pm.mesh), area, 1e-3 * area);
  // Adaptive spacing beats a parameter-uniform grid at the same tolerance.
  EXPECT_LT(pm.triangles, uniformGridTriangles(*s, 0.0042));
  // Rings near the poles need fewer nodes than the widest one.
  EXPECT_LT(pm.min_ring_nodes, pm.max_ring_nodes / 2);
}

TEST(PrintMesh, FlattenedEllipsoidIsClosedAndHasTheRightVolume) {
  const auto s = makeSpheroid(kA, 7.0, kB);
  const PrintMesh pm = makePrintMesh(*s, {0.01, {}});
  expectClosedValidTriangles(pm.mesh);
  const double volume = 4.0 / 3.0 * M_PI * kA * 7.0 * kB;
  EXPECT_LT(std::abs(signedVolume(pm.mesh) - volume), 0.01 * 2 * test::spheroidArea(kA, kB));
  EXPECT_LE(pm.max_chord_mm, 0.01);
}

TEST(PrintMesh, CgalFindsItClosedOutwardAndFreeOfSelfIntersections) {
  for (const auto& s : {makeSpheroid(kA, kB, kB), makeSpheroid(kA, 7.0, kB), test::makeFittedFish()}) {
    const PrintMesh pm = makePrintMesh(*s, {0.02, {}});
    const MeshValidation v = validateMesh(pm.mesh);
    EXPECT_TRUE(v.closed);
    EXPECT_TRUE(v.consistentlyOriented);
    EXPECT_TRUE(v.orientedOutward);
    EXPECT_EQ(v.parts, 1u);
    EXPECT_EQ(v.degenerateFaces, 0u);
    EXPECT_TRUE(v.selfIntersectionsChecked);
    EXPECT_FALSE(v.selfIntersecting);
  }
}

TEST(PrintMesh, TargetTriangleCountWithinOnePercent) {
  const auto s = makeSpheroid(kA, kB, kB);
  for (std::size_t target : {500u, 5000u, 258609u}) {
    PrintMeshOptions options;
    options.targetTriangles = target;
    const PrintMesh pm = makePrintMesh(*s, options);
    SCOPED_TRACE(target);
    EXPECT_NEAR(static_cast<double>(pm.triangles), static_cast<double>(target), 0.01 * target);
    expectClosedValidTriangles(pm.mesh);
    EXPECT_GT(pm.max_chord_mm, 0.0);
  }
}

TEST(PrintMesh, SameOutputWithOneOrTwoThreads) {
  const auto s = makeSpheroid(kA, 9.0, kB);
  PrintMeshOptions one{0.01, {}, 1}, two{0.01, {}, 2};
  const PrintMesh a = makePrintMesh(*s, one), b = makePrintMesh(*s, two);
  ASSERT_EQ(a.mesh.faces, b.mesh.faces);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  EXPECT_EQ(a.max_chord_mm, b.max_chord_mm);
}

void expectSameMesh(const PrintMesh& a, const PrintMesh& b) {
  ASSERT_EQ(a.mesh.faces, b.mesh.faces);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  EXPECT_EQ(a.max_chord_mm, b.max_chord_mm);
  EXPECT_EQ(a.tolerance_mm, b.tolerance_mm);
  EXPECT_EQ(a.refinement_passes, b.refinement_passes);
}

TEST(PrintMesh, SameOutputWithAnyThreadCount) {
  const auto s = makeSpheroid(kA, 9.0, kB);
  const PrintMesh one = makePrintMesh(*s, {0.01, {}, 1});
  for (int threads : {3, 7, 0}) expectSameMesh(one, makePrintMesh(*s, {0.01, {}, threads}));
  // the triangle-count search makes its layouts on the threads too
  const PrintMesh counted = makePrintMesh(*s, {0.01, 30000, 1});
  expectSameMesh(counted, makePrintMesh(*s, {0.01, 30000, 3}));
  EXPECT_EQ(PrintMeshOptions{}.threads, 0) << "default: one per hardware thread";
}

TEST(PrintMesh, RejectsBadOptions) {
  const auto s = makeSpheroid();
  for (double tol : {0.0, -1.0, std::nan("")}) {
    try {
      makePrintMesh(*s, {tol, {}});
      ADD_FAILURE() << "accepted tolerance " << tol;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
    }
  }
  PrintMeshOptions zero;
  zero.targetTriangles = 0;
  EXPECT_THROW(makePrintMesh(*s, zero), Error);
  try {
    makePrintMesh(*s, {0.01, {}, -1});
    ADD_FAILURE() << "accepted -1 threads";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
  }
}

TEST(PrintMesh, FittedFishAgainstOpenCascadeProjection) {
  const auto s = test::makeFittedFish();
  ASSERT_TRUE(s->IsUPeriodic());
  const double tol = 0.01;
  const PrintMesh pm = makePrintMesh(*s, {tol, {}});
  expectClosedValidTriangles(pm.mesh);
  EXPECT_LE(pm.max_chord_mm, tol);
  // Independent check: project samples of every 211th triangle with OpenCASCADE.
  double worst = 0.0;
  GeomAPI_ProjectPointOnSurf projector;
  double u0, u1, v0, v1;
  s->Bounds(u0, u1, v0, v1);
  for (std::size_t f = 0; f < pm.mesh.faces.size(); f += 211) {
    const auto& face = pm.mesh.faces[f];
    const auto &a = pm.mesh.vertices[face[0]], &b = pm.mesh.vertices[face[1]], &c = pm.mesh.vertices[face[2]];
    for (const Eigen::Vector3d& p : {Eigen::Vector3d((a + b + c) / 3), Eigen::Vector3d((a + b) / 2),
                                     Eigen::Vector3d((b + c) / 2), Eigen::Vector3d((a + c) / 2)}) {
      projector.Init(gp_Pnt(p.x(), p.y(), p.z()), s, u0, u1, v0, v1);
      if (projector.NbPoints() == 0) continue;
      worst = std::max(worst, projector.LowerDistance());
    }
  }
  EXPECT_GT(worst, 0.0);
  EXPECT_LE(worst, tol * 1.001);
  // Grid meshes of the same surface close up too.
  const Mesh grid = makeGridMesh(*s, highGridOptions());
  EXPECT_EQ(test::checkEdges(grid).boundaryOrNonManifold, 0u);
  EXPECT_GT(signedVolume(grid), 0.0);
}

}  // namespace
}  // namespace bodymodel
