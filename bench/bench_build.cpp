// The whole `bodymodel build` of the shipped sample, as a user runs it (program start,
// every stage, every file). Targets: <= 0.6 s wall on a 2-core machine and at least 5 times
// faster than the OpenCASCADE route below; peak memory <= 300 MB (the `peak_rss_mb`
// counter: the largest child process so far).
//
// Against it, the route a user would otherwise take with OpenCASCADE alone: a
// BRepOffsetAPI_ThruSections loft through the same faired sections, closed by the snout and
// tail tips as vertex sections, then BRepMesh_IncrementalMesh at the print mesh's chord
// (one SLA-50 layer, absolute). After the runs one line compares the two:
//   build/bench/bench_build
//
// The loft needs two departures from its defaults to give a body at all (OpenCASCADE 7.6):
//  - its compatibility step (BRepFill_CompatibleWires) throws "BRepFill :: profiles are
//    inconsistent" on the sections as faired, which start at different places around the
//    body; so every section is handed over starting at its dorsal rail contact and running
//    toward the fish's right, as our sweep orders them;
//  - with the default chord-length parametrization the span from the last section to the
//    tail tip (85 mm) balloons to metres (centripetal: ~100 mm); iso-parametric stays on the
//    body (its volume is then within about 1 % of ours).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Poly_Triangulation.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/pipeline.hpp"

namespace {

using namespace bodymodel;
namespace fs = std::filesystem;

const char* const kRecipe = BODYMODEL_SOURCE_DIR "/samples/albifrons/recipe.toml";

// What the print mesh of our build is held to; the peer meshes at the same chord.
const double kLayerMm = PrintMeshOptions{}.maxChordMm;
constexpr double kAngularDeflectionRad = 0.5;  // BRepMesh's default

// What the closing comparison line needs from each benchmark: wall time per iteration of its
// timed loop (the mean over repetitions), its triangles, or why it failed. Kept here rather
// than by a reporter, so that the library's own reporters and flags stay as they are.
struct Outcome {
  double totalMs = 0;     // sum over repetitions of the wall time per iteration
  double totalCpuMs = 0;  // likewise CPU time (user + system, every thread or child process)
  int repetitions = 0;
  double triangles = 0;
  std::string error;
  double meanMs() const { return totalMs / repetitions; }
  double meanCpuMs() const { return totalCpuMs / repetitions; }
};
std::map<std::string, Outcome>& outcomes() {  // "ours", "peer"
  static std::map<std::string, Outcome> all;
  return all;
}

// CPU time used so far by this process (RUSAGE_SELF) or its finished children (RUSAGE_CHILDREN).
double cpuMs(int who) {
  rusage usage{};
  getrusage(who, &usage);
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// Wall and CPU time of one benchmark's timed loop, from before it started.
struct LoopClock {
  int who;  // whose CPU time counts: RUSAGE_SELF or RUSAGE_CHILDREN
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpuMs(who);
};

// Records the loop's times per iteration, and puts the CPU time in the `cpu_ms` counter (the
// figure to compare on a loaded machine; the library's CPU column sees this thread only).
void recordTime(const char* name, const LoopClock& start, benchmark::State& state) {
  if (state.iterations() == 0) return;
  const double iterations = static_cast<double>(state.iterations());
  Outcome& o = outcomes()[name];
  o.totalMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start.wall).count() / iterations;
  const double cpu = (cpuMs(start.who) - start.cpu) / iterations;
  o.totalCpuMs += cpu;
  ++o.repetitions;
  state.counters["cpu_ms"] = cpu;
}

void recordError(const char* name, benchmark::State& state, const std::string& error) {
  outcomes()[name].error = error;
  state.SkipWithError(error.c_str());
}

struct MeshFigures {
  double triangles = 0;
  double volumeMm3 = 0;
};

// The print mesh's figures from the manifest of a finished build.
MeshFigures printMeshFigures(const fs::path& outputFolder) {
  std::ifstream in(outputFolder / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest.is_discarded()) return {};
  for (const auto& output : manifest.value("outputs", nlohmann::json::array()))
    if (output.value("kind", "") == "print-mesh")
      return {output.value("faces", 0.0), output["validation"].value("volume_mm3", 0.0)};
  return {};
}

void BM_BuildSample(benchmark::State& state) {
  const fs::path out = fs::temp_directory_path() / "bodymodel_bench_build";
  const std::string command = std::string(BODYMODEL_PROGRAM) + " build " + kRecipe + " -o " + out.string() + " --quiet";
  const LoopClock start{RUSAGE_CHILDREN};
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      recordError("ours", state, "bodymodel build failed");
      return;
    }
  }
  recordTime("ours", start, state);
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  state.counters["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  const MeshFigures print = printMeshFigures(out);
  state.counters["triangles"] = outcomes()["ours"].triangles = print.triangles;
  state.counters["volume_mm3"] = print.volumeMm3;
  fs::remove_all(out);
}
BENCHMARK(BM_BuildSample)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The same build through the library, in this process (what a tracker or the Python module
// pays): bodymodel::build, then writeOutputs. No program start.
void BM_BuildLibrary(benchmark::State& state) {
  const fs::path out = fs::temp_directory_path() / "bodymodel_bench_build_library";
  const Recipe recipe = recipeFromInputs({kRecipe});
  for (auto _ : state) {
    const BodyModel model = build(recipe);
    writeOutputs(model, out);
    benchmark::DoNotOptimize(model.print.mesh.triangles);
    fs::remove_all(out);
  }
}
BENCHMARK(BM_BuildLibrary)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The sample's faired curves, as the build makes them (recipe options, recipe units).
const CurveSet& sampleCurves() {
  static const CurveSet curves = [] {
    BuildOptions options;
    options.stopAfter = BuildStage::Curves;
    return build(recipeFromInputs({kRecipe}), options).curves;
  }();
  return curves;
}

gp_Pnt midpoint(const gp_Pnt& a, const gp_Pnt& b) { return gp_Pnt(0.5 * (a.XYZ() + b.XYZ())); }

// The tips where our sweep puts its poles: midway between the rails' snout ends, and tail ends.
gp_Pnt snoutTip(const CurveSet& c) { return midpoint(c.dorsalRail.curve->StartPoint(), c.ventralRail.curve->StartPoint()); }
gp_Pnt tailTip(const CurveSet& c) { return midpoint(c.dorsalRail.curve->EndPoint(), c.ventralRail.curve->EndPoint()); }

// The faired (periodic) section, starting at its dorsal rail contact and running toward the
// fish's right (+y), so that the loft's sections match without its compatibility step failing.
Handle(Geom_BSplineCurve) alignedSection(const FairedCurve& section) {
  Handle(Geom_BSplineCurve) curve = Handle(Geom_BSplineCurve)::DownCast(section.curve->Copy());
  const double first = curve->FirstParameter(), last = curve->LastParameter();
  double origin = first + section.dorsal.sectionParameter * (last - first);
  gp_Pnt point;
  gp_Vec tangent;
  curve->D1(origin, point, tangent);
  if (tangent.Y() < 0) {
    curve->Reverse();
    origin = first + last - origin;
  }
  if (origin >= last) origin -= last - first;
  curve->SetOrigin(origin, Precision::PConfusion());
  return curve;
}

TopoDS_Wire sectionWire(const Handle(Geom_BSplineCurve)& section) {
  return BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(section).Edge()).Wire();
}

std::size_t triangleCount(const TopoDS_Shape& shape) {
  std::size_t triangles = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(ex.Current()), location);
    if (!t.IsNull()) triangles += static_cast<std::size_t>(t->NbTriangles());
  }
  return triangles;
}

// OpenCASCADE alone: loft (a smooth solid, vertex ends) and mesh. The wires and vertices are
// made inside the loop too, so that every round lofts and meshes fresh topology.
void BM_OccLoftAndMesh(benchmark::State& state) {
  const CurveSet& curves = sampleCurves();
  std::vector<Handle(Geom_BSplineCurve)> sections;
  for (const FairedCurve& section : curves.sections) sections.push_back(alignedSection(section));
  TopoDS_Shape solid;
  const LoopClock start{RUSAGE_SELF};
  for (auto _ : state) {
    try {
      BRepOffsetAPI_ThruSections loft(Standard_True, Standard_False);
      loft.SetParType(Approx_IsoParametric);
      loft.AddVertex(BRepBuilderAPI_MakeVertex(snoutTip(curves)));
      for (const auto& section : sections) loft.AddWire(sectionWire(section));
      loft.AddVertex(BRepBuilderAPI_MakeVertex(tailTip(curves)));
      loft.Build();
      if (!loft.IsDone()) {
        recordError("peer", state, "BRepOffsetAPI_ThruSections: not done");
        return;
      }
      solid = loft.Shape();
      // In parallel over faces, as our build meshes on two threads (the loft has one face).
      BRepMesh_IncrementalMesh mesher(solid, kLayerMm, Standard_False, kAngularDeflectionRad, Standard_True);
      if (!mesher.IsDone()) {
        recordError("peer", state, "BRepMesh_IncrementalMesh: not done");
        return;
      }
    } catch (const Standard_Failure& failure) {
      recordError("peer", state, std::string("OpenCASCADE: ") + failure.DynamicType()->Name() + ": " + failure.GetMessageString());
      return;
    }
  }
  recordTime("peer", start, state);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // this process: the build above ran in children
  state.counters["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  state.counters["triangles"] = outcomes()["peer"].triangles = static_cast<double>(triangleCount(solid));
  GProp_GProps volume;
  BRepGProp::VolumeProperties(solid, volume);
  state.counters["volume_mm3"] = volume.Mass();  // negative if the solid came out inside-out
}
BENCHMARK(BM_OccLoftAndMesh)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto peer = outcomes().find("peer"), ours = outcomes().find("ours");
  if (peer == outcomes().end() || ours == outcomes().end()) return 0;  // filtered out
  if (!peer->second.error.empty() || !ours->second.error.empty()) {
    std::printf("peer/ours: no comparison: %s\n", (peer->second.error.empty() ? ours : peer)->second.error.c_str());
    return 0;
  }
  const Outcome &p = peer->second, &o = ours->second;
  std::printf("peer/ours: OCC loft+mesh %.1f ms, bodymodel build %.1f ms, ratio %.2fx (CPU: %.1f ms, %.1f ms, %.2fx); "
              "triangles: OCC %.0f, bodymodel print mesh %.0f\n",
              p.meanMs(), o.meanMs(), p.meanMs() / o.meanMs(), p.meanCpuMs(), o.meanCpuMs(), p.meanCpuMs() / o.meanCpuMs(),
              p.triangles, o.triangles);
  return 0;
}
