// STEP and IGES writers: a closed solid reads back as one valid closed solid with the same
// volume, and two writes give the same bytes.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/cad_writers.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

class CadWriters : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bodymodel_cad_writers_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "a");
    fs::create_directories(dir_ / "b");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr double kRadius = 20.0;
double sphereVolume() { return 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius; }

TopoDS_Shape analyticSphere() { return BRepPrimAPI_MakeSphere(kRadius).Shape(); }
// The same sphere with its face as a NURBS (B-spline) surface, like a swept body.
TopoDS_Shape bsplineSphere() { return BRepBuilderAPI_NurbsConvert(analyticSphere(), true).Shape(); }

double volumeOf(const TopoDS_Shape& shape) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  return props.Mass();
}

// Exactly one solid, valid, whose shells are closed; returns its volume.
double expectOneValidClosedSolid(const TopoDS_Shape& shape) {
  EXPECT_FALSE(shape.IsNull());
  int solids = 0;
  TopoDS_Shape solid;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next(), ++solids) solid = e.Current();
  EXPECT_EQ(solids, 1);
  if (solids != 1) return 0.0;
  EXPECT_TRUE(BRepCheck_Analyzer(solid).IsValid());
  for (TopExp_Explorer e(solid, TopAbs_SHELL); e.More(); e.Next()) EXPECT_TRUE(BRep_Tool::IsClosed(e.Current()));
  return volumeOf(solid);
}

TopoDS_Shape readStep(const fs::path& path) {
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.string().c_str()), IFSelect_RetDone) << path;
  reader.TransferRoots();
  return reader.OneShape();
}

TopoDS_Shape readIges(const fs::path& path) {
  IGESControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.string().c_str()), IFSelect_RetDone) << path;
  reader.TransferRoots();
  return reader.OneShape();
}

TEST_F(CadWriters, StepRoundTripKeepsOneClosedSolidAndItsVolume) {
  for (const TopoDS_Shape& shape : {analyticSphere(), bsplineSphere()}) {
    writeStep(shape, dir_ / "a" / "fish.step", {"A. albifrons cast 1"});
    const double volume = expectOneValidClosedSolid(readStep(dir_ / "a" / "fish.step"));
    EXPECT_NEAR(volume / sphereVolume(), 1.0, 1e-3);
  }
}

TEST_F(CadWriters, IgesRoundTripKeepsOneClosedSolidAndItsVolume) {
  for (const TopoDS_Shape& shape : {analyticSphere(), bsplineSphere()}) {
    writeIges(shape, dir_ / "a" / "fish.igs", {"A. albifrons cast 1"});
    const double volume = expectOneValidClosedSolid(readIges(dir_ / "a" / "fish.igs"));
    EXPECT_NEAR(volume / sphereVolume(), 1.0, 1e-3);
  }
}

TEST_F(CadWriters, StepHeaderIsFixedAndNamesTheSpecimen) {
  const TopoDS_Shape shape = bsplineSphere();
  writeStep(shape, dir_ / "a" / "fish.step", {"knifefish 7"});
  writeStep(shape, dir_ / "b" / "fish.step", {"knifefish 7"});
  const std::string bytes = readBytes(dir_ / "a" / "fish.step");
  EXPECT_TRUE(bytes == readBytes(dir_ / "b" / "fish.step")) << "STEP bytes differ between runs";
  EXPECT_NE(bytes.find("'2000-01-01T00:00:00'"), std::string::npos);
  EXPECT_NE(bytes.find("specimen: knifefish 7"), std::string::npos);
  EXPECT_NE(bytes.find("PRODUCT('knifefish 7'"), std::string::npos);
  EXPECT_NE(bytes.find("AUTOMOTIVE_DESIGN"), std::string::npos) << "AP214 schema";
  EXPECT_NE(bytes.find("SI_UNIT(.MILLI.,.METRE.)"), std::string::npos) << "millimetres";
}

TEST_F(CadWriters, IgesHeaderIsFixedAndNamesTheSpecimen) {
  const TopoDS_Shape shape = bsplineSphere();
  writeIges(shape, dir_ / "a" / "fish.igs", {"knifefish 7"});
  writeIges(shape, dir_ / "b" / "fish.igs", {"knifefish 7"});
  const std::string bytes = readBytes(dir_ / "a" / "fish.igs");
  EXPECT_TRUE(bytes == readBytes(dir_ / "b" / "fish.igs")) << "IGES bytes differ between runs";
  EXPECT_NE(bytes.find("15H20000101.000000"), std::string::npos);
  EXPECT_NE(bytes.find("11Hknifefish 7"), std::string::npos);
  EXPECT_NE(bytes.find("2HMM"), std::string::npos) << "millimetres";
}

TEST_F(CadWriters, FailuresAreErrorsNamingThePath) {
  const fs::path missing = dir_ / "no such folder" / "fish.step";
  for (bool step : {true, false}) {
    const fs::path path = step ? missing : missing.parent_path() / "fish.igs";
    try {
      step ? writeStep(analyticSphere(), path) : writeIges(analyticSphere(), path);
      ADD_FAILURE() << "expected an error for " << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Io);
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(writeStep(TopoDS_Shape(), dir_ / "a" / "null.step"), Error);
  EXPECT_THROW(writeIges(TopoDS_Shape(), dir_ / "a" / "null.igs"), Error);
}

}  // namespace
}  // namespace bodymodel
