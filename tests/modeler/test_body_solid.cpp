// The closed solid of a swept body: valid, one closed shell, outward, and its volume agrees
// with the analytic truth body's.
#include <gtest/gtest.h>

#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <BRep_Tool.hxx>

#include "bodymodel/body_solid.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/simulate/parametric_body.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/sweep.hpp"

using namespace bodymodel;

namespace {
// Volume of the truth body by the divergence theorem on a dense mesh of it.
double meshVolume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& f : mesh.faces) {
    const int corners = Mesh::isTriangle(f) ? 3 : 4;
    for (int k = 1; k + 1 < corners; ++k)
      v += mesh.vertices[f[0]].dot(mesh.vertices[f[k]].cross(mesh.vertices[f[k + 1]])) / 6.0;
  }
  return v;
}
}  // namespace

TEST(BodySolid, SweptBodyIsOneValidClosedSolidWithTheTruthVolume) {
  SimulateOptions o;
  o.seed = 11;
  const SimulatedCast cast = simulateCast(o);
  const BodySurface body = sweepSurface(buildCurveSet(cast.session));
  const BodySolid solid = makeBodySolid(body.surface);
  EXPECT_TRUE(BRepCheck_Analyzer(solid.solid).IsValid());
  int shells = 0, solids = 0;
  for (TopExp_Explorer e(solid.solid, TopAbs_SOLID); e.More(); e.Next()) ++solids;
  for (TopExp_Explorer e(solid.solid, TopAbs_SHELL); e.More(); e.Next()) {
    ++shells;
    EXPECT_TRUE(BRep_Tool::IsClosed(TopoDS::Shell(e.Current())));
  }
  EXPECT_EQ(solids, 1);
  EXPECT_EQ(shells, 1);
  const double truthVolume = meshVolume(ParametricBody(cast.body).mesh(800, 256));
  EXPECT_GT(solid.volumeMm3, 0.0);
  // a 0.1 mm RMS surface error over ~13000 mm2 of skin moves the volume by about 1 %
  EXPECT_NEAR(solid.volumeMm3, truthVolume, 0.015 * truthVolume) << "truth " << truthVolume;
}

// The quadrature on the knot spans is exact for the volume of a polynomial surface: it agrees
// with OpenCASCADE's adaptive integration run to a tolerance far below the one a build uses.
TEST(BodySolid, VolumeAndAreaAgreeWithOpenCascadesAdaptiveIntegration) {
  SimulateOptions o;
  o.seed = 4;
  const BodySurface body = sweepSurface(buildCurveSet(simulateCast(o).session));
  const BodySolid solid = makeBodySolid(body.surface);
  GProp_GProps volume, area;
  BRepGProp::VolumeProperties(solid.solid, volume, 1e-8);
  BRepGProp::SurfaceProperties(solid.solid, area, 1e-8);
  EXPECT_NEAR(solid.volumeMm3, volume.Mass(), 1e-6 * volume.Mass());
  EXPECT_NEAR(solid.areaMm2, area.Mass(), 1e-6 * area.Mass());
}

// The four-face copy written to STEP: the same solid, bounded by four quarter faces.
TEST(BodySolid, TheExchangeSolidIsTheSameSolidInFourFaces) {
  SimulateOptions o;
  o.seed = 4;
  const BodySolid solid = makeBodySolid(sweepSurface(buildCurveSet(simulateCast(o).session)).surface);
  EXPECT_TRUE(BRepCheck_Analyzer(solid.exchangeSolid).IsValid());
  int solids = 0, shells = 0, faces = 0;
  for (TopExp_Explorer e(solid.exchangeSolid, TopAbs_SOLID); e.More(); e.Next()) ++solids;
  for (TopExp_Explorer e(solid.exchangeSolid, TopAbs_SHELL); e.More(); e.Next()) {
    ++shells;
    EXPECT_TRUE(BRep_Tool::IsClosed(TopoDS::Shell(e.Current())));
  }
  for (TopExp_Explorer e(solid.exchangeSolid, TopAbs_FACE); e.More(); e.Next()) ++faces;
  EXPECT_EQ(solids, 1);
  EXPECT_EQ(shells, 1);
  EXPECT_EQ(faces, 4);
  GProp_GProps volume, area;
  BRepGProp::VolumeProperties(solid.exchangeSolid, volume, 1e-8);
  BRepGProp::SurfaceProperties(solid.exchangeSolid, area, 1e-8);
  EXPECT_NEAR(volume.Mass(), solid.volumeMm3, 1e-6 * solid.volumeMm3);
  EXPECT_NEAR(area.Mass(), solid.areaMm2, 1e-6 * solid.areaMm2);
}
