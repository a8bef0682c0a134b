// The tessellators' fast tensor-grid evaluator agrees with OpenCASCADE's own D1.
#include <gtest/gtest.h>

#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include "../../modeler/src/surface_evaluator.hpp"
#include "tess_test_surfaces.hpp"

namespace bodymodel {
namespace {

void expectMatchesOcc(const Geom_BSplineSurface& s) {
  const detail::SurfaceEvaluator eval(s);
  double u0, u1, v0, v1;
  s.Bounds(u0, u1, v0, v1);
  EXPECT_EQ(eval.u0(), u0);
  EXPECT_EQ(eval.v1(), v1);
  for (int j = 0; j <= 20; ++j) {
    const double v = v0 + (v1 - v0) * j / 20.0;
    const auto line = eval.isoV(v);
    for (int i = 0; i <= 37; ++i) {
      const double u = u0 + (u1 - u0) * i / 37.0;
      gp_Pnt p;
      gp_Vec du, dv;
      s.D1(u, v, p, du, dv);
      const auto mine = eval.eval(line, u);
      const double scale = 1.0 + gp_Vec(p.XYZ()).Magnitude();
      EXPECT_NEAR((mine.p - Eigen::Vector3d(p.X(), p.Y(), p.Z())).norm(), 0.0, 1e-12 * scale) << u << " " << v;
      EXPECT_NEAR((mine.su - Eigen::Vector3d(du.X(), du.Y(), du.Z())).norm(), 0.0, 1e-9 * (1 + du.Magnitude()));
      EXPECT_NEAR((mine.sv - Eigen::Vector3d(dv.X(), dv.Y(), dv.Z())).norm(), 0.0, 1e-9 * (1 + dv.Magnitude()));
      EXPECT_NEAR((eval.point(line, u) - mine.p).norm(), 0.0, 1e-12 * scale);
    }
  }
  // Periodic in u: one period further gives the same point.
  EXPECT_NEAR((eval.point(u0 + 0.3 * (u1 - u0), v0 + 0.5 * (v1 - v0)) -
               eval.point(u1 + 0.3 * (u1 - u0), v0 + 0.5 * (v1 - v0))).norm(), 0.0, 1e-9);
}

TEST(SurfaceEvaluator, MatchesOccOnRationalSpheroid) { expectMatchesOcc(*test::makeSpheroid(95, 8, 12)); }

TEST(SurfaceEvaluator, MatchesOccOnPeriodicFittedSurface) {
  TColgp_Array2OfPnt points(1, 12, 1, 9);
  for (int j = 1; j <= 9; ++j)
    for (int i = 1; i <= 12; ++i) {
      const double a = 2 * M_PI * (i - 1) / 12, r = 5 + j;
      points(i, j) = gp_Pnt(10.0 * j, r * std::sin(a), 1.3 * r * std::cos(a));
    }
  GeomAPI_PointsToBSplineSurface fit;
  fit.Interpolate(points, Approx_IsoParametric, Standard_True);
  ASSERT_TRUE(fit.Surface()->IsUPeriodic());
  expectMatchesOcc(*fit.Surface());
}

}  // namespace
}  // namespace bodymodel
