// The B-rep report of STEP and IGES files for `inspect`: known answers for a box, and a
// Boolean check that runs past its time limit reported as not finished, not as an error.
#include <gtest/gtest.h>

#include <BRepPrimAPI_MakeBox.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPControl_Writer.hxx>

#include <unistd.h>

#include <filesystem>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/cad_reader.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

class CadReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodymodel_cad_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape();
    STEPControl_Writer step;
    step.Transfer(box, STEPControl_AsIs);
    step.Write((dir_ / "box.step").c_str());
    IGESControl_Controller::Init();
    IGESControl_Writer iges("MM", 1);
    iges.AddShape(box);
    iges.ComputeModel();
    iges.Write((dir_ / "box.iges").c_str());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CadReader, ABoxHasItsKnownCountsChecksAndMeasures) {
  for (const char* name : {"box.step", "box.iges"}) {
    SCOPED_TRACE(name);
    const CadValidation v = readCadValidation(dir_ / name);
    EXPECT_EQ(v.format, std::string(name).ends_with(".step") ? "STEP" : "IGES");
    EXPECT_EQ(v.solids, 1u);
    EXPECT_EQ(v.shells, 1u);
    EXPECT_EQ(v.closedShells, 1u);
    EXPECT_EQ(v.faces, 6u);
    EXPECT_EQ(v.edges, 12u);
    EXPECT_TRUE(v.closed);
    EXPECT_TRUE(v.valid);
    ASSERT_TRUE(v.booleanValid.has_value()) << v.booleanNote;
    EXPECT_TRUE(*v.booleanValid);
    EXPECT_TRUE(v.booleanFindings.empty());
    ASSERT_TRUE(v.volumeMm3.has_value());
    EXPECT_NEAR(*v.volumeMm3, 6000.0, 1e-6);
    EXPECT_NEAR(v.areaMm2, 2200.0, 1e-6);
  }
}

TEST_F(CadReader, ABooleanCheckPastItsTimeIsReportedAsNotFinished) {
  CadReadOptions options;
  options.booleanCheckTimeout = std::chrono::milliseconds(1);
  const CadValidation v = readCadValidation(dir_ / "box.step", options);
  EXPECT_FALSE(v.booleanValid.has_value());
  EXPECT_EQ(v.booleanNote, "not finished within 0.001 s");
  EXPECT_TRUE(v.valid);  // the rest of the report stands
  EXPECT_EQ(v.faces, 6u);
}

TEST_F(CadReader, OnlyStepAndIgesNamesAreCadFiles) {
  for (const char* name : {"a.step", "a.STP", "a.igs", "a.IGES"}) EXPECT_TRUE(isCadFile(name)) << name;
  for (const char* name : {"a.stl", "a.3mf", "step", "a.step.txt"}) EXPECT_FALSE(isCadFile(name)) << name;
}

}  // namespace
}  // namespace bodymodel
