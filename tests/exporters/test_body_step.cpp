// The body solid through STEP and IGES: one valid closed solid comes back with its volume.
#include <gtest/gtest.h>

#include <BOPAlgo_CheckResult.hxx>
#include <BRepAlgoAPI_Check.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>

#include <unistd.h>

#include <filesystem>

#include "bodymodel/body_solid.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/exporters/cad_writers.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/sweep.hpp"

using namespace bodymodel;

namespace {
int countSolids(const TopoDS_Shape& s) {
  int n = 0;
  for (TopExp_Explorer e(s, TopAbs_SOLID); e.More(); e.Next()) ++n;
  return n;
}
double volumeOf(const TopoDS_Shape& s) {
  GProp_GProps g;
  BRepGProp::VolumeProperties(s, g, 1e-5);  // adaptive, as makeBodySolid measures it
  return g.Mass();
}
}  // namespace

TEST(BodyStep, SweptSolidSurvivesStepAndIgesRoundTrips) {
  const SimulatedCast cast = simulateCast({});
  const BodySolid solid = makeBodySolid(sweepSurface(buildCurveSet(cast.session)).surface);
  const auto dir = std::filesystem::temp_directory_path() / ("bodymodel_body_step_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);

  writeStep(solid.solid, dir / "body.step", {"test fish"});
  STEPControl_Reader step;
  ASSERT_EQ(step.ReadFile((dir / "body.step").c_str()), IFSelect_RetDone);
  step.TransferRoots();
  const TopoDS_Shape fromStep = step.OneShape();
  EXPECT_EQ(countSolids(fromStep), 1);
  EXPECT_TRUE(BRepCheck_Analyzer(fromStep).IsValid());
  EXPECT_NEAR(volumeOf(fromStep), solid.volumeMm3, 0.001 * solid.volumeMm3);

  writeIges(solid.solid, dir / "body.igs", {"test fish"});
  IGESControl_Reader iges;
  ASSERT_EQ(iges.ReadFile((dir / "body.igs").c_str()), IFSelect_RetDone);
  iges.TransferRoots();
  const TopoDS_Shape fromIges = iges.OneShape();
  EXPECT_EQ(countSolids(fromIges), 1);
  EXPECT_NEAR(volumeOf(fromIges), solid.volumeMm3, 0.001 * solid.volumeMm3);
  std::filesystem::remove_all(dir);
}

// What FreeCAD's shape.check(True) runs: BRepAlgoAPI_Check on the four-face STEP solid read
// back (test_outputs checks the sample's surface.step, on which the one-face solid failed).
TEST(BodyStep, TheStepSolidReadBackPassesBRepAlgoApiCheck) {
  const BodySolid solid = makeBodySolid(sweepSurface(buildCurveSet(simulateCast({}).session)).surface);
  const auto dir = std::filesystem::temp_directory_path() / ("bodymodel_body_step_check_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  writeStep(solid.exchangeSolid, dir / "surface.step", {"test fish"});
  STEPControl_Reader step;
  ASSERT_EQ(step.ReadFile((dir / "surface.step").c_str()), IFSelect_RetDone);
  step.TransferRoots();
  const TopoDS_Shape fromStep = step.OneShape();
  EXPECT_EQ(countSolids(fromStep), 1);
  EXPECT_TRUE(BRepCheck_Analyzer(fromStep).IsValid());
  BRepAlgoAPI_Check check(fromStep, /*bTestSE=*/Standard_True, /*bTestSI=*/Standard_True);
  EXPECT_TRUE(check.IsValid()) << check.Result().Size() << " finding(s), the first of status "
                               << (check.Result().IsEmpty() ? -1 : int(check.Result().First().GetCheckStatus()));
  EXPECT_NEAR(volumeOf(fromStep), solid.volumeMm3, 1e-5 * solid.volumeMm3);
  std::filesystem::remove_all(dir);
}
