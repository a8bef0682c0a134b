// Mesh validation against shapes with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodymodel/error.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "modeler/mesh_shapes.hpp"

namespace bodymodel {
namespace {

using test::cubeMesh;

void expectClosedOutwardManifold(const MeshValidation& v) {
  EXPECT_TRUE(v.manifold);
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.consistentlyOriented);
  EXPECT_TRUE(v.orientedOutward);
  EXPECT_EQ(v.boundaryEdges, 0u);
  EXPECT_EQ(v.nonManifoldEdges, 0u);
  EXPECT_EQ(v.nonManifoldVertices, 0u);
  EXPECT_EQ(v.degenerateFaces, 0u);
  EXPECT_TRUE(v.selfIntersectionsChecked);
  EXPECT_FALSE(v.selfIntersecting);
}

TEST(MeshValidation, CubeOfQuads) {
  const MeshValidation v = validateMesh(cubeMesh(10.0, {1, 2, 3}));
  EXPECT_EQ(v.vertices, 8u);
  EXPECT_EQ(v.faces, 6u);
  EXPECT_EQ(v.quadFaces, 6u);
  EXPECT_EQ(v.triangleFaces, 0u);
  EXPECT_EQ(v.triangles, 12u);
  EXPECT_EQ(v.edges, 12u);  // the quad diagonals are not edges
  EXPECT_EQ(v.parts, 1u);
  expectClosedOutwardManifold(v);
  ASSERT_TRUE(v.volume.has_value());
  EXPECT_NEAR(*v.volume, 1000.0, 1e-9);
  EXPECT_NEAR(v.signedVolume, 1000.0, 1e-9);  // closed: independent of the origin
  EXPECT_NEAR(v.area, 600.0, 1e-9);
  EXPECT_DOUBLE_EQ(v.shortestEdge, 10.0);
  EXPECT_DOUBLE_EQ(v.longestEdge, 10.0);
  EXPECT_TRUE(v.boxMin.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(v.boxMax.isApprox(Eigen::Vector3d(11, 12, 13)));
}

TEST(MeshValidation, Octahedron) {
  const double r = 7.0;
  const MeshValidation v = validateMesh(test::octahedronMesh(r));
  EXPECT_EQ(v.vertices, 6u);
  EXPECT_EQ(v.triangles, 8u);
  EXPECT_EQ(v.edges, 12u);
  expectClosedOutwardManifold(v);
  EXPECT_NEAR(*v.volume, 4.0 / 3.0 * r * r * r, 1e-9);
  EXPECT_NEAR(v.area, 4.0 * std::sqrt(3.0) * r * r, 1e-9);
  EXPECT_NEAR(v.shortestEdge, r * std::sqrt(2.0), 1e-12);
}

TEST(MeshValidation, UvSphereApproachesTheSphere) {
  const double r = 20.0;
  const Mesh sphere = test::uvSphereMesh(r, 63, 128);
  const MeshValidation v = validateMesh(sphere);
  EXPECT_EQ(v.faces, 64u * 128u);
  EXPECT_EQ(v.triangleFaces, 2u * 128u);
  EXPECT_EQ(v.vertices, 63u * 128u + 2u);
  expectClosedOutwardManifold(v);
  // Inscribed polyhedron: slightly smaller; with 64 × 128 faces within 0.2 %.
  EXPECT_LT(*v.volume, test::sphereVolume(r));
  EXPECT_NEAR(*v.volume / test::sphereVolume(r), 1.0, 2e-3);
  EXPECT_LT(v.area, test::sphereArea(r));
  EXPECT_NEAR(v.area / test::sphereArea(r), 1.0, 2e-3);
}

// A copy with its vertices moved (rounded to float32, then one pulled outward) and renumbered
// (reversed) has the figures a full validation of the copy finds, and the original's topology.
TEST(MeshValidation, AMovedCopyIsMeasuredAtItsOwnPositions) {
  const Mesh sphere = test::uvSphereMesh(20.0, 31, 64);
  const MeshValidation original = validateMesh(sphere);
  Mesh moved = sphere;
  const std::size_t n = moved.vertices.size();
  std::reverse(moved.vertices.begin(), moved.vertices.end());
  for (auto& f : moved.faces)
    for (int k = 0; k < (Mesh::isTriangle(f) ? 3 : 4); ++k) f[k] = static_cast<std::uint32_t>(n - 1 - f[k]);
  for (auto& p : moved.vertices) p = p.cast<float>().cast<double>();
  moved.vertices[n / 2] *= 1.5;  // one bump: volume, area, longest edge and box all change
  MeshValidationOptions noSelfTest;
  noSelfTest.checkSelfIntersections = false;
  const MeshValidation expected = validateMesh(moved, noSelfTest);
  const MeshValidation v = validateMovedMesh(moved, original, noSelfTest);
  EXPECT_EQ(v.vertices, expected.vertices);
  EXPECT_EQ(v.faces, expected.faces);
  EXPECT_EQ(v.edges, expected.edges);
  EXPECT_EQ(v.parts, expected.parts);
  EXPECT_EQ(v.closed, expected.closed);
  EXPECT_EQ(v.orientedOutward, expected.orientedOutward);
  EXPECT_EQ(v.degenerateFaces, expected.degenerateFaces);
  ASSERT_TRUE(v.volume && expected.volume);
  EXPECT_EQ(*v.volume, *expected.volume);
  EXPECT_GT(*v.volume, *original.volume);
  EXPECT_EQ(v.signedVolume, expected.signedVolume);
  EXPECT_DOUBLE_EQ(v.area, expected.area);
  EXPECT_GT(v.area, original.area);
  EXPECT_EQ(v.shortestEdge, expected.shortestEdge);
  EXPECT_EQ(v.longestEdge, expected.longestEdge);
  EXPECT_GT(v.longestEdge, original.longestEdge);
  EXPECT_EQ(v.boxMin, expected.boxMin);
  EXPECT_EQ(v.boxMax, expected.boxMax);
  EXPECT_FALSE(v.selfIntersectionsChecked);
}

// A copy of a mesh that is not one closed, oriented shell is validated in full.
TEST(MeshValidation, AMovedCopyOfTwoPartsIsValidatedInFull) {
  Mesh two = cubeMesh(10.0);
  const Mesh other = cubeMesh(10.0, {20, 0, 0});
  const auto offset = static_cast<std::uint32_t>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (Mesh::Face f : other.faces) {
    for (int k = 0; k < 4; ++k) f[k] += offset;
    two.faces.push_back(f);
  }
  const MeshValidation original = validateMesh(two);
  ASSERT_EQ(original.parts, 2u);
  const MeshValidation v = validateMovedMesh(two, original);
  EXPECT_EQ(v.parts, 2u);
  EXPECT_TRUE(v.selfIntersectionsChecked);  // validateMesh with the options given
  EXPECT_NEAR(*v.volume, 2000.0, 1e-9);
}

TEST(MeshValidation, AHoleIsNotClosedAndItsRimIsCounted) {
  Mesh open = cubeMesh(10.0);
  open.faces.pop_back();  // remove the +x face: a square hole with 4 rim edges
  const MeshValidation v = validateMesh(open);
  EXPECT_FALSE(v.closed);
  EXPECT_TRUE(v.manifold);
  EXPECT_TRUE(v.consistentlyOriented);
  EXPECT_FALSE(v.orientedOutward);  // undefined without a closed surface
  EXPECT_EQ(v.boundaryEdges, 4u);
  EXPECT_FALSE(v.volume.has_value());
  EXPECT_NEAR(v.area, 500.0, 1e-9);
  EXPECT_EQ(v.parts, 1u);
}

TEST(MeshValidation, AnInsideOutMeshIsDetected) {
  const MeshValidation v = validateMesh(test::flipped(cubeMesh(10.0)));
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.consistentlyOriented);
  EXPECT_FALSE(v.orientedOutward);
  EXPECT_NEAR(v.signedVolume, -1000.0, 1e-9);
  EXPECT_NEAR(*v.volume, 1000.0, 1e-9);  // the enclosed volume is still known
}

TEST(MeshValidation, OneFlippedFaceBreaksConsistency) {
  Mesh m = test::octahedronMesh(5.0);
  std::swap(m.faces[3][1], m.faces[3][2]);
  const MeshValidation v = validateMesh(m);
  EXPECT_TRUE(v.closed);
  EXPECT_FALSE(v.consistentlyOriented);
  EXPECT_FALSE(v.orientedOutward);
  EXPECT_NEAR(*v.volume, 4.0 / 3.0 * 125.0, 1e-9);  // CGAL re-orients the copy
}

TEST(MeshValidation, TwoDisjointCubesAreTwoParts) {
  const Mesh two = test::combined(cubeMesh(10.0), cubeMesh(5.0, {20, 0, 0}));
  const MeshValidation v = validateMesh(two);
  EXPECT_EQ(v.parts, 2u);
  expectClosedOutwardManifold(v);
  EXPECT_NEAR(*v.volume, 1000.0 + 125.0, 1e-9);
  EXPECT_NEAR(v.area, 600.0 + 150.0, 1e-9);
  EXPECT_DOUBLE_EQ(v.shortestEdge, 5.0);
  EXPECT_DOUBLE_EQ(v.longestEdge, 10.0);
}

TEST(MeshValidation, CubesSharingOnlyACornerHaveANonManifoldVertex) {
  Mesh two = test::combined(cubeMesh(10.0), cubeMesh(10.0, {10, 10, 10}));
  // Weld the second cube's corner (0,0,0)+offset (its vertex 8) onto the first's vertex 7.
  for (auto& f : two.faces)
    for (auto& i : f)
      if (i == 8) i = 7;
  const MeshValidation v = validateMesh(two);
  EXPECT_EQ(v.nonManifoldVertices, 1u);
  EXPECT_EQ(v.nonManifoldEdges, 0u);
  EXPECT_EQ(v.unreferencedVertices, 1u);
  EXPECT_FALSE(v.manifold);
  EXPECT_FALSE(v.closed);
  EXPECT_EQ(v.parts, 2u);  // connected through edges: the shared corner does not join them
}

TEST(MeshValidation, ThreeFacesOnAnEdgeAreNonManifold) {
  Mesh fin;
  fin.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.faces = {{0, 1, 2, Mesh::kNone}, {1, 0, 3, Mesh::kNone}, {0, 1, 4, Mesh::kNone}};
  const MeshValidation v = validateMesh(fin);
  EXPECT_EQ(v.nonManifoldEdges, 1u);
  EXPECT_EQ(v.boundaryEdges, 6u);
  EXPECT_FALSE(v.manifold);
  EXPECT_FALSE(v.closed);
}

TEST(MeshValidation, SelfIntersectionIsFoundAndCanBeSwitchedOff) {
  // Two cubes that overlap, as one mesh: every face is fine, the surfaces cross.
  const Mesh overlapping = test::combined(cubeMesh(10.0), cubeMesh(10.0, {5, 5, 5}));
  const MeshValidation v = validateMesh(overlapping);
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.selfIntersectionsChecked);
  EXPECT_TRUE(v.selfIntersecting);
  ASSERT_TRUE(v.selfIntersectionAt);  // a face of a crossing pair: both cubes span 5..10 on every axis
  EXPECT_TRUE((v.selfIntersectionAt->array() >= 0.0).all() && (v.selfIntersectionAt->array() <= 15.0).all());
  EXPECT_FALSE(validateMesh(cubeMesh(10.0)).selfIntersecting);
  EXPECT_FALSE(validateMesh(cubeMesh(10.0)).selfIntersectionAt);

  MeshValidationOptions fast;
  fast.checkSelfIntersections = false;
  const MeshValidation unchecked = validateMesh(overlapping, fast);
  EXPECT_FALSE(unchecked.selfIntersectionsChecked);
  EXPECT_FALSE(unchecked.selfIntersecting);
}

TEST(MeshValidation, DegenerateFacesAreCounted) {
  // A tetrahedron with one extra vertex on the midpoint of an edge, split into a zero-area
  // triangle: the surface is still closed, and one face is degenerate.
  Mesh m;
  m.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {5, 0, 0}};
  constexpr auto N = Mesh::kNone;
  m.faces = {{0, 2, 4, N}, {4, 2, 1, N}, {0, 4, 3, N}, {4, 1, 3, N}, {1, 2, 3, N}, {0, 3, 2, N}};
  MeshValidation v = validateMesh(m);
  EXPECT_EQ(v.degenerateFaces, 0u);
  EXPECT_TRUE(v.closed);
  EXPECT_NEAR(*v.volume, 1000.0 / 6.0, 1e-9);
  // Now a needle: move the tetrahedron's apex onto the base edge's line.
  m.vertices[3] = {2.5, 0, 0};
  v = validateMesh(m);
  EXPECT_GE(v.degenerateFaces, 2u);  // (0,4,3) and (4,1,3) collapse onto the x axis
  // Two vertices at the same place collapse the edge between them: the two quads that
  // share the edge are degenerate, the third quad at the moved corner is merely warped.
  Mesh q = cubeMesh(1.0);
  q.vertices[1] = q.vertices[0];
  v = validateMesh(q);
  EXPECT_EQ(v.degenerateFaces, 2u);
  EXPECT_DOUBLE_EQ(v.shortestEdge, 0.0);
  // A face that repeats a vertex index is degenerate too.
  Mesh r = cubeMesh(1.0);
  r.faces.push_back({0, 0, 1, N});
  EXPECT_EQ(validateMesh(r).degenerateFaces, 1u);
  // The tolerance is a length: a 1 µm sliver is degenerate at 2 µm, not at the default.
  Mesh sliver;
  sliver.vertices = {{0, 0, 0}, {10, 0, 0}, {5, 0.001, 0}};
  sliver.faces = {{0, 1, 2, N}};
  EXPECT_EQ(validateMesh(sliver).degenerateFaces, 0u);
  MeshValidationOptions coarse;
  coarse.degenerateToleranceMm = 0.002;
  EXPECT_EQ(validateMesh(sliver, coarse).degenerateFaces, 1u);
}

TEST(MeshValidation, BadIndicesAreAGeometryError) {
  Mesh m = cubeMesh(1.0);
  m.faces[4][2] = 8;
  try {
    validateMesh(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Geometry);
    EXPECT_NE(std::string(e.what()).find("face 4"), std::string::npos);
  }
}

TEST(MeshValidation, EmptyMesh) {
  const MeshValidation v = validateMesh(Mesh{});
  EXPECT_EQ(v.faces, 0u);
  EXPECT_EQ(v.parts, 0u);
  EXPECT_FALSE(v.closed);
  EXPECT_FALSE(v.manifold);
}

// On two threads a large mesh is tested as two halves split in x, plus the faces near the cut:
// crossings within either half and across the cut are found, as on one thread.
TEST(MeshValidation, SelfIntersectionsOfALargeMeshAreFoundOnAnyThreadCount) {
  const double r = 50.0;
  const Mesh sphere = test::uvSphereMesh(r, 100, 120);  // 24,000 triangles: big enough to split
  const auto found = [](const Mesh& m, int threads) {
    MeshValidationOptions o;
    o.threads = threads;
    return validateMesh(m, o).selfIntersecting;
  };
  for (int threads : {1, 2, 3}) {
    EXPECT_FALSE(found(sphere, threads)) << threads;
    EXPECT_FALSE(found(test::combined(sphere, cubeMesh(4.0, {-2, -2, -2})), threads)) << "a cube inside, apart; " << threads;
    for (const Eigen::Vector3d centre : {Eigen::Vector3d(0, 0, r), Eigen::Vector3d(-r, 0, 0), Eigen::Vector3d(r, 0, 0)}) {
      const Mesh crossing = test::combined(sphere, cubeMesh(2.0, centre - Eigen::Vector3d(1, 1, 1)));
      EXPECT_TRUE(found(crossing, threads)) << "a cube through the surface at x = " << centre.x() << "; " << threads;
    }
  }
}

}  // namespace
}  // namespace bodymodel
