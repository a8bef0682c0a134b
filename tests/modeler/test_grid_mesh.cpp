// Grid meshes on analytic spheroids: counts, numbering, orientation, spacing.
#include <gtest/gtest.h>

#include <cmath>

#include "bodymodel/error.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "tess_test_surfaces.hpp"

namespace bodymodel {
namespace {

using test::makeSpheroid;

struct GridCase {
  int L, A;
};

class GridCounts : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridCounts, FacesNodesAndNumbering) {
  const auto [L, A] = GetParam();
  const auto s = makeSpheroid(95, 8, 12);  // flattened sideways: b ≠ c
  const Mesh mesh = makeGridMesh(*s, {L, A, StationSpacing::ArcLength});
  ASSERT_EQ(mesh.faces.size(), static_cast<std::size_t>(L * A));
  ASSERT_EQ(mesh.vertices.size(), static_cast<std::size_t>((L - 1) * A + 2));
  // Node 0 is the snout pole (x = 0), the last node the tail pole (x = 190).
  EXPECT_NEAR(mesh.vertices.front().norm(), 0.0, 1e-9);
  EXPECT_NEAR((mesh.vertices.back() - Eigen::Vector3d(190, 0, 0)).norm(), 0.0, 1e-9);
  for (int k = 0; k + 1 < L; ++k) {
    const auto& first = mesh.vertices[static_cast<std::size_t>(1 + k * A)];
    const auto& second = mesh.vertices[static_cast<std::size_t>(2 + k * A)];
    EXPECT_NEAR(first.y(), 0.0, 1e-9) << "ring " << k << " starts on the dorsal rail";
    EXPECT_GT(first.z(), 0.0) << "ring " << k << " starts dorsally";
    EXPECT_GT(second.y(), 0.0) << "ring " << k << " goes toward the right (+y)";
  }
  // Pole bands are triangle fans, all others quads; face order band by band.
  for (int i = 0; i < A; ++i) {
    EXPECT_TRUE(Mesh::isTriangle(mesh.faces[static_cast<std::size_t>(i)]));
    EXPECT_EQ(mesh.faces[static_cast<std::size_t>(i)][0], 0u);
    EXPECT_TRUE(Mesh::isTriangle(mesh.faces[static_cast<std::size_t>((L - 1) * A + i)]));
  }
  for (std::size_t f = static_cast<std::size_t>(A); f < static_cast<std::size_t>((L - 1) * A); ++f)
    EXPECT_FALSE(Mesh::isTriangle(mesh.faces[f]));
  // Closed, consistently oriented, outward.
  const auto edges = test::checkEdges(mesh);
  EXPECT_EQ(edges.boundaryOrNonManifold, 0u);
  EXPECT_EQ(edges.misoriented, 0u);
  EXPECT_GT(signedVolume(mesh), 0.0);
  // Every node lies on the ellipsoid.
  for (const auto& p : mesh.vertices) {
    const double q = std::pow((p.x() - 95) / 95, 2) + std::pow(p.y() / 8, 2) + std::pow(p.z() / 12, 2);
    EXPECT_NEAR(q, 1.0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, GridCounts,
                         ::testing::Values(GridCase{15, 6}, GridCase{70, 22}, GridCase{2, 3}, GridCase{5, 17}));

TEST(GridMesh, DefaultsAreTheTrackingAndReconstructionModels) {
  const auto s = makeSpheroid();
  const Mesh low = makeGridMesh(*s, lowGridOptions());
  const Mesh high = makeGridMesh(*s, highGridOptions());
  EXPECT_EQ(low.faces.size(), 90u);
  EXPECT_EQ(low.vertices.size(), 86u);
  EXPECT_EQ(high.faces.size(), 1540u);
  EXPECT_EQ(high.vertices.size(), 1520u);
}

TEST(GridMesh, StationsAtEqualMidlineArcLength) {
  const auto s = makeSpheroid();
  const int L = 15, A = 6;
  const Mesh mesh = makeGridMesh(*s, {L, A, StationSpacing::ArcLength});
  // On a spheroid the midline is the x axis: stations at equal x steps of 190 / L.
  std::vector<double> xs{0.0};
  for (int k = 0; k + 1 < L; ++k) xs.push_back(mesh.vertices[static_cast<std::size_t>(1 + k * A)].x());
  xs.push_back(190.0);
  for (std::size_t k = 1; k < xs.size(); ++k) EXPECT_NEAR(xs[k] - xs[k - 1], 190.0 / L, 0.01 * 190.0 / L);
}

TEST(GridMesh, NodesAtEqualRingArcLength) {
  const double by = 6, cz = 12;
  const auto s = makeSpheroid(95, by, cz);  // elliptic rings: equal u would not be equal arc
  const int L = 10, A = 12;
  const Mesh mesh = makeGridMesh(*s, {L, A, StationSpacing::ArcLength});
  for (int k = 0; k + 1 < L; ++k) {
    // The ring at x is the ellipse (r·by sin θ, r·cz cos θ); arc length by Simpson's rule.
    const auto& first = mesh.vertices[static_cast<std::size_t>(1 + k * A)];
    const double r = first.z() / cz;
    auto theta = [&](const Eigen::Vector3d& p) {
      double t = std::atan2(p.y() / by, p.z() / cz);
      return t < 0 ? t + 2 * M_PI : t;
    };
    auto arc = [&](double t0, double t1) {
      const int n = 200;
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        const double t = t0 + (t1 - t0) * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * r * std::hypot(by * std::cos(t), cz * std::sin(t));
      }
      return sum * (t1 - t0) / (3 * n);
    };
    const double ring = arc(0, 2 * M_PI);
    for (int i = 0; i < A; ++i) {
      const double t0 = theta(mesh.vertices[static_cast<std::size_t>(1 + k * A + i)]);
      const double t1 = i + 1 < A ? theta(mesh.vertices[static_cast<std::size_t>(2 + k * A + i)]) : 2 * M_PI;
      EXPECT_NEAR(arc(t0, t1), ring / A, 0.01 * ring / A) << "ring " << k << " node " << i;
    }
  }
}

TEST(GridMesh, CurvatureSpacingClustersAtTheEnds) {
  const auto s = makeSpheroid();
  const int L = 20, A = 6;
  const Mesh uniform = makeGridMesh(*s, {L, A, StationSpacing::ArcLength});
  const Mesh curved = makeGridMesh(*s, {L, A, StationSpacing::Curvature});
  // The spheroid bends most at its ends: the first ring moves toward the snout.
  EXPECT_LT(curved.vertices[1].x(), 0.7 * uniform.vertices[1].x());
  EXPECT_EQ(curved.faces.size(), uniform.faces.size());
  EXPECT_GT(signedVolume(curved), 0.0);
  // Stations stay in order snout → tail.
  for (int k = 1; k + 1 < L; ++k)
    EXPECT_LT(curved.vertices[static_cast<std::size_t>(1 + (k - 1) * A)].x(),
              curved.vertices[static_cast<std::size_t>(1 + k * A)].x());
}

TEST(GridMesh, VolumeConvergesToTheSpheroid) {
  const auto s = makeSpheroid();
  const double exact = 4.0 / 3.0 * M_PI * 95 * 12 * 12;
  const double coarse = signedVolume(makeGridMesh(*s, {15, 6}));
  const double fine = signedVolume(makeGridMesh(*s, {140, 64}));
  EXPECT_LT(std::abs(fine - exact), std::abs(coarse - exact));
  EXPECT_NEAR(fine, exact, 0.01 * exact);
}

TEST(GridMesh, RejectsTooFewStationsOrFacesAround) {
  const auto s = makeSpheroid();
  for (const GridMeshOptions bad : {GridMeshOptions{1, 6}, GridMeshOptions{15, 2}, GridMeshOptions{0, 0}}) {
    try {
      makeGridMesh(*s, bad);
      ADD_FAILURE() << "accepted " << bad.stations << "x" << bad.around;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
    }
  }
}

TEST(GridMesh, WorksOnAnyParameterRange) {
  // The same spheroid reparametrized to u ∈ [0, 1), v ∈ [0, 1] gives the same nodes.
  const auto s = makeSpheroid();
  Handle(Geom_BSplineSurface) unit = Handle(Geom_BSplineSurface)::DownCast(s->Copy());
  TColStd_Array1OfReal uk(1, unit->NbUKnots()), vk(1, unit->NbVKnots());
  unit->UKnots(uk);
  unit->VKnots(vk);
  for (int i = 1; i <= uk.Length(); ++i) uk(i) = (uk(i) - uk(1)) / (uk(uk.Upper()) - uk(1));
  for (int i = 1; i <= vk.Length(); ++i) vk(i) = (vk(i) - vk(1)) / (vk(vk.Upper()) - vk(1));
  unit->SetUKnots(uk);
  unit->SetVKnots(vk);
  const Mesh a = makeGridMesh(*s, {15, 6});
  const Mesh b = makeGridMesh(*unit, {15, 6});
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_NEAR((a.vertices[i] - b.vertices[i]).norm(), 0.0, 1e-3);  // arc-length tables differ
}

}  // namespace
}  // namespace bodymodel
