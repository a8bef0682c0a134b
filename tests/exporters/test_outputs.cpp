// writeOutputs and manifestJson on a model of the shipped sample: every file listed, every
// file re-imports with the listed counts, and a failure leaves nothing behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include <BRepAlgoAPI_Check.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>

#include "output_folder_support.hpp"
#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "bodymodel/pipeline.hpp"

using namespace bodymodel;
namespace fs = std::filesystem;

namespace {

const BodyModel& sample() {
  static const BodyModel model = build(recipeFromInputs({fs::path(BODYMODEL_SOURCE_DIR) / "samples/albifrons/recipe.toml"}));
  return model;
}

fs::path scratch(const std::string& name) { return bodymodel::test::scratchPath("outputs", name); }

const nlohmann::json* output(const nlohmann::json& manifest, const std::string& path) {
  return bodymodel::test::manifestOutput(manifest, path);
}

// admesh's figure after `label`, or -1.
long admeshFigure(const std::string& report, const std::string& label) {
  const auto at = report.find(label);
  if (at == std::string::npos) return -1L;
  return std::strtol(report.c_str() + report.find(':', at) + 1, nullptr, 10);
}

}  // namespace

TEST(Outputs, EveryWrittenFileIsListedWithCountsThatReimport) {
  const fs::path out = scratch("all");
  const auto paths = writeOutputs(sample(), out);
  ASSERT_EQ(paths.back(), "manifest.json");
  nlohmann::json m;
  std::ifstream(out / "manifest.json") >> m;
  std::set<std::string> listed;
  for (const auto& o : m["outputs"]) listed.insert(o["path"].get<std::string>());
  EXPECT_EQ(listed.size() + 1, paths.size());
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json") continue;
    EXPECT_TRUE(listed.count(name)) << name << " written but not in the manifest";
  }
  for (const auto& p : listed) EXPECT_TRUE(fs::exists(out / p)) << p;
  EXPECT_EQ((*output(m, "low-15x6.obj"))["grid"], nlohmann::json({15, 6}));
  ASSERT_TRUE(output(m, "low-15x6.bin"));
  EXPECT_EQ((*output(m, "low-15x6.bin"))["of"], "low-15x6.gltf");
  for (const std::string f : {"low-15x6.obj", "low-15x6.ply", "low-15x6.off", "high-70x22.obj", "high-70x22.ply"}) {
    const Mesh mesh = readMesh(out / f);
    const auto* o = output(m, f);
    ASSERT_TRUE(o) << f;
    EXPECT_EQ(mesh.faces.size(), (*o)["faces"].get<std::size_t>()) << f;
    EXPECT_EQ(mesh.vertices.size(), (*o)["vertices"].get<std::size_t>()) << f;
  }
  for (const std::string f : {"low-15x6.3mf", "low-15x6.gltf", "high-70x22.3mf", "high-70x22.gltf", "print.stl", "print.3mf"}) {
    const Mesh mesh = readMesh(out / f);
    const auto* o = output(m, f);
    ASSERT_TRUE(o) << f;
    EXPECT_EQ(mesh.triangleCount(), (*o)["validation"]["triangles"].get<std::size_t>()) << f;
  }
  EXPECT_EQ(m["quality"]["print"]["watertight"], true);
  EXPECT_EQ(m["quality"]["solid"]["volume_mm3"].get<double>(), sample().solid.volumeMm3);
  for (const char* stage : {"read", "curves", "sweep", "print mesh", "write"}) EXPECT_TRUE(m["timings_ms"].contains(stage)) << stage;
  fs::remove_all(out);
}

TEST(Outputs, AdmeshReadsThePrintStlAsOnePartWithoutBadFacets) {
  if (std::system("command -v admesh > /dev/null 2>&1") != 0) GTEST_SKIP() << "admesh is not installed";
  const fs::path out = scratch("admesh");
  writeOutputs(sample(), out);
  std::string report;
  FILE* pipe = popen(("admesh " + (out / "print.stl").string() + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) report += buffer;
  if (pipe) pclose(pipe);
  EXPECT_EQ(admeshFigure(report, "Number of parts"), 1) << report;
  EXPECT_EQ(admeshFigure(report, "Degenerate facets"), 0) << report;
  EXPECT_EQ(admeshFigure(report, "Total disconnected facets"), 0) << report;
  fs::remove_all(out);
}

TEST(Outputs, FormatsOfTheRecipeDecideTheFiles) {
  BodyModel m = sample();
  m.recipe.formats = {OutputFormat::Obj, OutputFormat::StlAscii};
  const fs::path out = scratch("formats");
  const auto paths = writeOutputs(m, out);
  EXPECT_EQ(paths, (std::vector<std::string>{"low-15x6.obj", "low-15x6-ascii.stl", "high-70x22.obj", "high-70x22-ascii.stl",
                                            "print-ascii.stl", "corrections.csv", "correction.png", "curves.json", "points.json", "tracking.json",
                                            "high-70x22-faces.csv", "high-70x22-nodes.csv", "report.html",
                                            "manifest.json"}));
  fs::remove_all(out);
}

// The high mesh's electrosensory tables at rest: one row per face and per node, and the face
// areas sum to the high mesh's area (its quads split as every writer splits them).
TEST(Outputs, TheHighMeshsElectrosensoryTablesAreWritten) {
  const BodyModel& m = sample();
  const fs::path out = scratch("tables");
  writeOutputs(m, out);
  const auto rows = [](const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "index,x_mm,y_mm,z_mm,nx,ny,nz,area_mm2,station_x_mm,angle_deg") << file;
    std::vector<std::vector<double>> values;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
      values.push_back(row);
    }
    return values;
  };
  const auto faces = rows(out / "high-70x22-faces.csv");
  EXPECT_EQ(faces.size(), m.high.mesh.faces.size());
  EXPECT_EQ(rows(out / "high-70x22-nodes.csv").size(), m.high.mesh.vertices.size());
  double area = 0, meshArea = 0;
  for (const auto& row : faces) area += row.at(7);
  const auto& v = m.high.mesh.vertices;
  for (const auto& f : m.high.mesh.faces) {
    meshArea += 0.5 * (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).norm();
    if (!Mesh::isTriangle(f)) meshArea += 0.5 * (v[f[2]] - v[f[0]]).cross(v[f[3]] - v[f[0]]).norm();
  }
  EXPECT_NEAR(area / meshArea, 1.0, 1e-9);
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(out / "manifest.json"));
  int listed = 0;
  for (const auto& o : manifest["outputs"]) listed += o["kind"] == "electrosensory-table";
  EXPECT_EQ(listed, 2);
  fs::remove_all(out);
}

TEST(Outputs, SameModelGivesTheSameBytesWhateverTheThreads) {
  const fs::path a = scratch("one"), b = scratch("two");
  WriteOptions one, two;
  one.threads = 1;
  two.threads = 2;
  writeOutputs(sample(), a, one);
  writeOutputs(sample(), b, two);
  const std::size_t compared = bodymodel::test::expectSameFilesButManifest(a, b);
  EXPECT_GE(compared, 17u);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Outputs, AFolderThatCannotBeMadeIsAnIoErrorAndLeavesNothing) {
  const fs::path blocker = scratch("blocker");
  std::ofstream(blocker) << "a file, not a folder";
  try {
    writeOutputs(sample(), blocker / "out");
    FAIL() << "wrote below a regular file";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
  }
  EXPECT_FALSE(fs::exists(blocker / "out"));
  fs::remove(blocker);
}

TEST(Outputs, AModelThatStoppedEarlyIsRefused) {
  BuildOptions options;
  options.stopAfter = BuildStage::Sweep;
  const BodyModel partial = build(sample().recipe, options);
  const fs::path out = scratch("partial");
  EXPECT_THROW(writeOutputs(partial, out), Error);
  EXPECT_FALSE(fs::exists(out));
}

// The sample's model with its print mesh folded through itself: the dorsal vertex nearest
// mid-body pushed down through the belly, and the mesh validated again (a real fold).
BodyModel withFoldedPrintMesh() {
  BodyModel m = sample();
  Mesh& mesh = m.print.mesh.mesh;
  const double middle = 0.5 * m.curves.bodyLengthMm;
  std::size_t top = 0;
  double lowest = 0.0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Point3& v = mesh.vertices[i];
    if (std::abs(v.x() - middle) < 3.0 && v.z() > mesh.vertices[top].z()) top = i;
    lowest = std::min(lowest, v.z());
  }
  mesh.vertices[top].z() = lowest - 2.0;
  m.print.validation = validateMesh(mesh);
  return m;
}

TEST(Outputs, AnUnprintableModelWritesNothingToItsFolderAndKeepsWhatItMadeBesideIt) {
  const BodyModel folded = withFoldedPrintMesh();
  ASSERT_TRUE(folded.print.validation.selfIntersecting);
  ASSERT_TRUE(printMeshProblem(folded).has_value());
  // An earlier build in the folder stays as it was.
  const fs::path out = scratch("unprintable"), failed = out.string() + ".failed";
  fs::remove_all(failed);
  writeOutputs(sample(), out);
  const std::string before = bodymodel::test::fileBytes(out / "manifest.json");
  try {
    refuseUnprintableModel(folded, out);
    FAIL() << "an unprintable model was let through";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Geometry);
    const std::string what = e.what();
    EXPECT_NE(what.find("the print mesh cannot be printed: it intersects itself near x = "), std::string::npos) << what;
    EXPECT_NE(what.find("self-intersecting true"), std::string::npos) << what;
    EXPECT_NE(what.find("everything made is in " + fs::weakly_canonical(failed).string()), std::string::npos) << what;
    EXPECT_NE(what.find("nothing was written to " + out.string()), std::string::npos) << what;
    // Named at the label line of the section nearest the fold, in the session file.
    EXPECT_EQ(fs::path(e.where().file).filename(), "session.txt") << what;
    EXPECT_GT(e.where().line, 0u) << what;
  }
  EXPECT_EQ(bodymodel::test::fileBytes(out / "manifest.json"), before);
  ASSERT_TRUE(fs::exists(failed / "print.stl"));
  EXPECT_EQ(readMesh(failed / "print.stl").vertices.size(), folded.print.mesh.mesh.vertices.size());
  nlohmann::json m;
  std::ifstream(failed / "manifest.json") >> m;
  ASSERT_TRUE(output(m, "print.stl"));
  EXPECT_EQ((*output(m, "print.stl"))["validation"]["self_intersecting"], true);
  EXPECT_EQ(m["quality"]["print"]["self_intersecting"], true);
  fs::remove_all(out);
  fs::remove_all(failed);
}

TEST(Outputs, APrintableModelIsLetThroughWithNothingWritten) {
  const fs::path out = scratch("printable"), failed = out.string() + ".failed";
  refuseUnprintableModel(sample(), out);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(failed));
}

// Each mesh file's entry says what the file holds: triangles in STL, 3MF and glTF (a quad is two),
// the faces as they are (quads too) in OBJ, PLY and OFF.
TEST(Outputs, EachMeshEntryCountsWhatItsFileHolds) {
  const fs::path out = scratch("held");
  writeOutputs(sample(), out);
  nlohmann::json m;
  std::ifstream(out / "manifest.json") >> m;
  const MeshValidation& low = sample().low.validation;
  ASSERT_GT(low.quadFaces, 0u);
  for (const std::string f : {"low-15x6.stl", "low-15x6.3mf", "low-15x6.gltf"}) {
    const auto& o = *output(m, f);
    EXPECT_EQ(o["faces"], low.triangles) << f;
    EXPECT_EQ(o["validation"]["quad_faces"], 0) << f;
    EXPECT_EQ(o["validation"]["closed"], low.closed) << f;
  }
  for (const std::string f : {"low-15x6.obj", "low-15x6.ply", "low-15x6.off"}) {
    const auto& o = *output(m, f);
    EXPECT_EQ(o["faces"], low.faces) << f;
    EXPECT_EQ(o["validation"]["quad_faces"], low.quadFaces) << f;
  }
  const auto& print = *output(m, "print.3mf");
  EXPECT_EQ(print["faces"], sample().print.validation.triangles);
  EXPECT_NEAR(print["validation"]["volume_mm3"].get<double>(), *sample().print.validation.volume, 1e-3)
      << "float32 coordinates move the volume by far less than a µm³ per mm³";
  fs::remove_all(out);
}

// A warning on each of many points (as a 10-million-point curve gives) makes neither
// manifest.json nor curves.json grow with them: counts by kind, the first lines of each, and
// warnings.txt (listed in the manifest) with at most 10,000 lines.
TEST(Outputs, ManyWarningsAreSummarisedByKind) {
  BodyModel m = sample();
  ASSERT_TRUE(m.warnings.empty());  // the sample has none: one of another kind first
  m.warnings.push_back(Warning{SourceLocation{}, "the dorsal photo is not used yet: the lateral bend and the width are not corrected"});
  for (std::size_t i = 0; i < 200000; ++i)
    m.warnings.push_back(Warning{SourceLocation{"session.txt", i + 10, 0}, "duplicate point in 'dorsal rail' removed (repeats line " +
                                                                             std::to_string(i + 9) + ")"});
  const fs::path out = scratch("warnings");
  const auto paths = writeOutputs(m, out);
  EXPECT_LT(fs::file_size(out / "manifest.json"), 40000u);
  EXPECT_LT(fs::file_size(out / "curves.json"), 20000u);
  nlohmann::json manifest;
  std::ifstream(out / "manifest.json") >> manifest;
  EXPECT_EQ(manifest["warning_count"], m.warnings.size());
  ASSERT_EQ(manifest["warning_kinds"].size(), 2u);
  EXPECT_EQ(manifest["warning_kinds"][1]["kind"], "duplicate point in '…' removed (repeats line #)");
  EXPECT_EQ(manifest["warning_kinds"][1]["count"], 200000);
  EXPECT_EQ(manifest["warning_kinds"][1]["first"].size(), 5u);
  EXPECT_EQ(manifest["warnings_file"], "warnings.txt");
  ASSERT_TRUE(output(manifest, "warnings.txt"));
  std::ifstream list(out / "warnings.txt");
  std::size_t lines = 0;
  std::string line, first, last;
  while (std::getline(list, line)) {
    if (lines++ == 0) first = line;
    last = line;
  }
  EXPECT_EQ(lines, 10001u);
  EXPECT_EQ(first, m.warnings.front().str());
  EXPECT_EQ(last, "... and 190001 more warnings (200001 in all; manifest.json counts them by kind)");
  fs::remove_all(out);
}

// The sample's surface.step read back passes what FreeCAD's shape.check(True) runs. Written
// from the one-face solid it failed: OpenCASCADE 7.6 found a "self-intersection" 1.3e-7 mm
// long at the pointed tail tip of the periodic face its reader rebuilds (docs/formats.md).
TEST(Outputs, TheWrittenStepSolidPassesBRepAlgoApiCheck) {
  const fs::path out = scratch("step_check");
  writeOutputs(sample(), out);
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile((out / "surface.step").c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  const TopoDS_Shape shape = reader.OneShape();
  int solids = 0;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++solids;
  EXPECT_EQ(solids, 1);
  EXPECT_TRUE(BRepCheck_Analyzer(shape).IsValid());
  BRepAlgoAPI_Check check(shape, /*bTestSE=*/Standard_True, /*bTestSI=*/Standard_True);
  EXPECT_TRUE(check.IsValid()) << check.Result().Size() << " finding(s)";
  fs::remove_all(out);
}
