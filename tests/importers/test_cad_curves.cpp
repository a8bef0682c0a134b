// STEP and IGES readers: round trips of curves built and written with OpenCASCADE, and bad input.
#include <gtest/gtest.h>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRep_Builder.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_IGESEntity.hxx>
#include <STEPControl_Writer.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TransferBRep.hxx>
#include <TransferBRep_ShapeMapper.hxx>
#include <Transfer_FinderProcess.hxx>
#include <XSControl_TransferWriter.hxx>
#include <XSControl_WorkSession.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>

#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>
#include <vector>
#include <unistd.h>

#include "importers/import_test_util.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;

// The curves of the round trips: a closed BSpline circle (radius 20 mm) and a 50 mm line.
struct TestCurves {
  Handle(Geom_BSplineCurve) circle;
  Handle(Geom_TrimmedCurve) line;
  TopoDS_Edge circleEdge, lineEdge;
  TopoDS_Compound both;

  TestCurves() {
    const gp_Circ circ(gp_Ax2(gp_Pnt(10, 0, 5), gp_Dir(1, 0, 0)), 20.0);
    circle = GeomConvert::CurveToBSplineCurve(new Geom_Circle(circ));
    line = new Geom_TrimmedCurve(new Geom_Line(gp_Pnt(0, 0, 30), gp_Dir(1, 0, 0)), 0.0, 50.0);
    circleEdge = BRepBuilderAPI_MakeEdge(circle);
    lineEdge = BRepBuilderAPI_MakeEdge(line);
    BRep_Builder builder;
    builder.MakeCompound(both);
    builder.Add(both, circleEdge);
    builder.Add(both, lineEdge);
  }
};

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("bodymodel-test-" + std::to_string(::getpid()) + "-" + name);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

double distanceToCurve(const Point3& p, const Handle(Geom_Curve)& curve) {
  GeomAPI_ProjectPointOnCurve projection(gp_Pnt(p.x(), p.y(), p.z()), curve);
  return projection.NbPoints() > 0 ? projection.LowerDistance() : 1e9;
}

// Checks the two curves came back: names, every point on its curve, ~1 mm spacing.
void expectRoundTrip(const DigitizedSession& s, const TestCurves& c, const std::string& file,
                     const std::string& circleName, const std::string& lineName) {
  if (s.curves.size() != 2u)
    for (const DigitizedCurve& curve : s.curves)
      std::cerr << "curve '" << curve.name << "' " << curve.points.size() << " points from "
              << curve.points.front().position.transpose() << " to " << curve.points.back().position.transpose() << "\n";
  ASSERT_EQ(s.curves.size(), 2u);
  const DigitizedCurve* circle = nullptr;
  const DigitizedCurve* line = nullptr;
  for (const DigitizedCurve& curve : s.curves) (curve.points.size() > 100 ? circle : line) = &curve;
  ASSERT_NE(circle, nullptr);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(circle->name, circleName);
  EXPECT_EQ(circle->role, roleFromName(circleName));
  EXPECT_EQ(line->name, lineName);
  EXPECT_EQ(circle->source.str(), file);
  // Length 2*pi*20 = 125.7 mm and 50 mm at ~1 mm: 127 and 51 points.
  EXPECT_NEAR(static_cast<double>(circle->points.size()), 127.0, 2.0);
  EXPECT_NEAR(static_cast<double>(line->points.size()), 51.0, 1.0);
  for (const DigitizedPoint& p : circle->points) {
    EXPECT_LT(distanceToCurve(p.position, c.circle), 1e-6);
    EXPECT_NEAR((p.position - Point3(10, 0, 5)).norm(), 20.0, 1e-6);
    EXPECT_EQ(p.source.file, file);
  }
  for (const DigitizedPoint& p : line->points) EXPECT_LT(distanceToCurve(p.position, c.line), 1e-6);
  for (std::size_t i = 1; i < line->points.size(); ++i)
    EXPECT_NEAR((line->points[i].position - line->points[i - 1].position).norm(), 1.0, 1e-6);
}

TEST(StepCurves, RoundTripKeepsGeometryAndNames) {
  const TestCurves c;
  STEPControl_Writer writer;
  ASSERT_EQ(writer.Transfer(c.both, STEPControl_AsIs), IFSelect_RetDone);
  // Name the curves the way CAD systems do: on the representation item of each edge.
  const Handle(Transfer_FinderProcess) fp = writer.WS()->TransferWriter()->FinderProcess();
  const std::pair<TopoDS_Edge, const char*> names[] = {{c.circleEdge, "section 3"}, {c.lineEdge, "dorsal rail"}};
  for (const auto& [edge, name] : names) {
    Handle(StepRepr_RepresentationItem) item;
    ASSERT_TRUE(fp->FindTypedTransient(TransferBRep::ShapeMapper(fp, edge), STANDARD_TYPE(StepRepr_RepresentationItem), item));
    item->SetName(new TCollection_HAsciiString(name));
  }
  const fs::path path = tempPath("curves.step");
  ASSERT_EQ(writer.Write(path.string().c_str()), IFSelect_RetDone);
  std::istringstream in(slurp(path));
  const DigitizedSession s = readStepCurves(in, "cast.step");
  expectRoundTrip(s, c, "cast.step", "section 3", "dorsal rail");
  // and through the extension dispatch
  const DigitizedSession viaFile = readDigitizerFile(path);
  EXPECT_EQ(viaFile.curves.size(), 2u);
  fs::remove(path);
}

TEST(StepCurves, UnnamedCurvesAndScale) {
  const TestCurves c;
  STEPControl_Writer writer;
  ASSERT_EQ(writer.Transfer(c.lineEdge, STEPControl_AsIs), IFSelect_RetDone);
  std::ostringstream out;
  const fs::path path = tempPath("line.stp");
  ASSERT_EQ(writer.Write(path.string().c_str()), IFSelect_RetDone);
  ImportOptions twice;
  twice.scaleToMm = 2.0;
  std::istringstream in(slurp(path));
  const DigitizedSession s = readStepCurves(in, "line.stp", twice);
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].name, "");
  EXPECT_NEAR(static_cast<double>(s.curves[0].points.size()), 101.0, 1.0);  // 100 mm after scaling
  for (const DigitizedPoint& p : s.curves[0].points) {
    EXPECT_NEAR(p.position.z(), 60.0, 1e-9);
    EXPECT_NEAR(p.position.y(), 0.0, 1e-9);
  }
  fs::remove(path);
}

TEST(IgesCurves, RoundTripKeepsGeometryAndNames) {
  const TestCurves c;
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 0);
  ASSERT_TRUE(writer.AddShape(c.circleEdge));
  ASSERT_TRUE(writer.AddShape(c.lineEdge));
  // IGES names: the 8-character entity label.
  const std::pair<TopoDS_Edge, const char*> names[] = {{c.circleEdge, "xsec 3"}, {c.lineEdge, "ventral"}};
  for (const auto& [edge, name] : names) {
    Handle(IGESData_IGESEntity) entity;
    ASSERT_TRUE(writer.TransferProcess()->FindTypedTransient(TransferBRep::ShapeMapper(writer.TransferProcess(), edge),
                                                             STANDARD_TYPE(IGESData_IGESEntity), entity));
    entity->SetLabel(new TCollection_HAsciiString(name));
  }
  writer.ComputeModel();
  const fs::path path = tempPath("curves.igs");
  ASSERT_TRUE(writer.Write(path.string().c_str()));
  std::istringstream in(slurp(path));
  const DigitizedSession s = readIgesCurves(in, "cast.igs");
  expectRoundTrip(s, c, "cast.igs", "xsec 3", "ventral");
  const DigitizedSession viaFile = readDigitizerFile(path);
  EXPECT_EQ(viaFile.curves.size(), 2u);
  fs::remove(path);
}

TEST(CadCurvesErrors, StepWithoutCurves) {
  const std::string empty =
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('none'),'2;1');\nFILE_NAME('e','2024-01-01T00:00:00',(''),(''),'','','');\n"
      "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n"
      "#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n";
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, empty, "bad.step"), "bad.step", "no curves");
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, "", "bad.step"), "bad.step:1", "no curves");
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, "garbage, not step\n", "bad.step"), "bad.step", "STEP");
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, std::string("ISO-10303-21;\0\0", 16), "bad.step"),
                     "bad.step:1", "binary");
}

// Found by fuzz_step: entities the OCC loader flags (here a DIRECTION with a broken real) made
// the transfer dereference an empty field and crash; now an error naming the entity's line.
TEST(CadCurvesErrors, StepWithFlaggedEntityIsRefused) {
  const fs::path path = fs::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/step/crash_line_point_wrong_type.step";
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, slurp(path), "crash.step"), "crash.step:26",
                     "invalid STEP entity #13");
}

// Found by fuzzing: an empty parameter among nested lists makes OCC 7.6's STEP loader
// dereference a null entity (in Interface_InterfaceModel::AddEntity), which killed the
// program; the reader now reads STEP in a child process first.
TEST(CadCurvesErrors, AStepFileThatCrashesOpenCascadesLoaderIsOneClearError) {
  const fs::path path = fs::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/step/crash_empty_parameter_in_nested_lists.step";
  EXPECT_INPUT_ERROR(testing::errorOf(&readStepCurves, slurp(path), "crash.step"), "crash.step",
                     "the file is damaged: OpenCASCADE's STEP reader crashed on it");
}

TEST(CadCurvesErrors, IgesWithoutCurves) {
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 0);
  ASSERT_TRUE(writer.AddShape(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)).Shape()));  // a point, no curve
  writer.ComputeModel();
  std::ostringstream out;
  ASSERT_TRUE(writer.Write(out));
  EXPECT_INPUT_ERROR(testing::errorOf(&readIgesCurves, out.str(), "bad.igs"), "bad.igs", "no curves");
  EXPECT_INPUT_ERROR(testing::errorOf(&readIgesCurves, "", "bad.igs"), "bad.igs:1", "no curves");
  EXPECT_INPUT_ERROR(testing::errorOf(&readIgesCurves, "hello\n", "bad.igs"), "bad.igs", "IGES");
}

// Builds may read on several threads at once (the Python module releases the GIL): STEP and
// IGES reads side by side each keep their own translator parameters (the IGES reader's keeps
// the circle one curve) and agree with a read on its own.
TEST(CadCurvesThreads, ReadsOnSeveralThreadsAgreeWithOneRead) {
  const TestCurves c;
  IGESControl_Controller::Init();
  IGESControl_Writer iges("MM", 0);
  ASSERT_TRUE(iges.AddShape(c.circleEdge));
  ASSERT_TRUE(iges.AddShape(c.lineEdge));
  iges.ComputeModel();
  std::ostringstream igesOut;
  ASSERT_TRUE(iges.Write(igesOut));
  STEPControl_Writer step;
  ASSERT_EQ(step.Transfer(c.both, STEPControl_AsIs), IFSelect_RetDone);
  const fs::path stepPath = tempPath("threads.step");
  ASSERT_EQ(step.Write(stepPath.string().c_str()), IFSelect_RetDone);
  const std::string igesText = igesOut.str(), stepText = slurp(stepPath);
  fs::remove(stepPath);

  using Read = DigitizedSession (*)(std::istream&, const std::string&, const ImportOptions&);
  const auto pointCounts = [](Read read, const std::string& text) {
    std::istringstream in(text);
    std::vector<std::size_t> counts;
    for (const DigitizedCurve& curve : read(in, "cast", {}).curves) counts.push_back(curve.points.size());
    return counts;
  };
  const auto igesOnce = pointCounts(&readIgesCurves, igesText);
  const auto stepOnce = pointCounts(&readStepCurves, stepText);
  ASSERT_EQ(igesOnce.size(), 2u);
  ASSERT_EQ(stepOnce.size(), 2u);

  std::vector<std::future<bool>> readers;
  for (int t = 0; t < 4; ++t)
    readers.push_back(std::async(std::launch::async, [&, t] {
      bool same = true;
      for (int i = 0; i < 3; ++i)
        same = same && ((t + i) % 2 == 0 ? pointCounts(&readIgesCurves, igesText) == igesOnce
                                         : pointCounts(&readStepCurves, stepText) == stepOnce);
      return same;
    }));
  for (auto& r : readers) EXPECT_TRUE(r.get());
}

}  // namespace
}  // namespace bodymodel

TEST(CadCurvesDamaged, AnIgesFileThatBreaksOpenCascadesParserIsOneClearError) {
  // OCC 7.6's IGES parser reads out of bounds on this input (found by fuzzing; a segfault
  // under AddressSanitizer, garbage otherwise); the reader parses IGES in a child process
  // first, so either way the result is one input error naming the file.
  const std::filesystem::path file =
      std::filesystem::path(BODYMODEL_SOURCE_DIR) / "tests/fuzz/corpus/iges/crash_iges_parameter_parser.igs";
  try {
    bodymodel::readDigitizerFile(file);
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
  }
}

// The input this crash was first reported with, when the checkout has it (skipped otherwise).
TEST(CadCurvesDamaged, TheReportedStepSegfaultIsOneClearError) {
  const std::filesystem::path file = std::filesystem::path(BODYMODEL_SHARED_DIR) / "regressions/step-reader-segv.step";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  try {
    bodymodel::readDigitizerFile(file);
    FAIL() << "no error";
  } catch (const bodymodel::Error& e) {
    EXPECT_EQ(e.kind(), bodymodel::ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": the file is damaged: OpenCASCADE's STEP reader crashed", 0), 0u)
        << e.what();
  }
}
