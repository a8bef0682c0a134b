// Print mesh speed and quality: our adaptive ring tessellation against OpenCASCADE's
// BRepMesh_IncrementalMesh on the same surface at the same maximum deviation.
//   build-tess/bench/bench_print_mesh --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Precision.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>

#include "../tests/modeler/tess_test_surfaces.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/importers/digitizer.hpp"
#include "bodymodel/print_mesh.hpp"
#include "bodymodel/sweep.hpp"

namespace {

using namespace bodymodel;

constexpr double kLayerMm = 0.0042;  // SLA-50 layer

// The real thing: the surface swept from the shipped A. albifrons sample.
Handle(Geom_BSplineSurface) sampleSurface() {
  static const Handle(Geom_BSplineSurface) surface =
      sweepSurface(buildCurveSet(readDigitizerFile(BODYMODEL_SOURCE_DIR "/samples/albifrons/session.txt"))).surface;
  return surface;
}

Handle(Geom_BSplineSurface) surfaceFor(int which) {
  if (which == 2) return sampleSurface();
  return which == 0 ? test::makeSpheroid(95, 12, 12) : test::makeFittedFish();
}

struct Quality {
  std::size_t parts = 0, degenerate = 0, openEdges = 0;
  double minAngleDeg = 180;  // smallest triangle corner
  double exactChord = -1;  // against the analytic spheroid, when the surface is one
};

Quality measure(const Mesh& mesh, bool spheroid) {
  Quality q;
  q.parts = test::connectedParts(mesh);
  q.openEdges = test::checkEdges(mesh).boundaryOrNonManifold;
  for (const auto& f : mesh.faces) {
    const auto& p = mesh.vertices;
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] ||
        (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm() < 1e-12)
      ++q.degenerate;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = p[f[(k + 1) % 3]] - p[f[k]], e2 = p[f[(k + 2) % 3]] - p[f[k]];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180 / M_PI;
      q.minAngleDeg = std::min(q.minAngleDeg, angle);
    }
  }
  if (spheroid) {
    q.exactChord = 0;
    for (const auto& f : mesh.faces) {
      const auto &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
      for (const Eigen::Vector3d& x : {Eigen::Vector3d((a + b + c) / 3), Eigen::Vector3d((a + b) / 2),
                                       Eigen::Vector3d((b + c) / 2), Eigen::Vector3d((c + a) / 2)})
        q.exactChord = std::max(q.exactChord, test::distanceToSpheroid(x, 95, 12));
    }
  }
  return q;
}

void report(benchmark::State& state, const Mesh& mesh, const Quality& q) {
  state.counters["triangles"] = static_cast<double>(mesh.faces.size());
  state.counters["parts"] = static_cast<double>(q.parts);
  state.counters["degenerate"] = static_cast<double>(q.degenerate);
  state.counters["min_angle_deg"] = q.minAngleDeg;
  state.counters["open_edges"] = static_cast<double>(q.openEdges);
  if (q.exactChord >= 0) state.counters["exact_chord_um"] = 1000 * q.exactChord;
}

void BM_OurPrintMesh(benchmark::State& state) {
  const auto surface = surfaceFor(static_cast<int>(state.range(0)));
  PrintMeshOptions options;
  options.maxChordMm = 1e-6 * static_cast<double>(state.range(2));
  options.threads = static_cast<int>(state.range(1));
  PrintMesh result;
  for (auto _ : state) {
    result = makePrintMesh(*surface, options);
    benchmark::DoNotOptimize(result.mesh.faces.data());
  }
  report(state, result.mesh, measure(result.mesh, state.range(0) == 0));
  state.counters["chord_um"] = 1000 * result.max_chord_mm;
  state.counters["rings"] = static_cast<double>(result.rings);
  state.counters["passes"] = result.refinement_passes;
  state.counters["uniform_grid_triangles"] = static_cast<double>(uniformGridTriangles(*surface, options.maxChordMm));
}

Mesh fromTriangulation(const TopoDS_Shape& shape) {
  Mesh mesh;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull()) continue;
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(loc.Transformation());
      mesh.vertices.emplace_back(p.X(), p.Y(), p.Z());
    }
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a, b, c;
      tri->Triangle(i).Get(a, b, c);
      if (face.Orientation() == TopAbs_REVERSED) std::swap(b, c);
      mesh.faces.push_back({base + a - 1, base + b - 1, base + c - 1, Mesh::kNone});
    }
  }
  return mesh;
}

void BM_OccIncrementalMesh(benchmark::State& state) {
  const auto surface = surfaceFor(static_cast<int>(state.range(0)));
  Mesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    TopoDS_Face face = BRepBuilderAPI_MakeFace(surface, Precision::Confusion());
    state.ResumeTiming();
    BRepMesh_IncrementalMesh mesher(face, kLayerMm, Standard_False, 0.5, Standard_False);
    state.PauseTiming();
    mesh = fromTriangulation(face);
    state.ResumeTiming();
  }
  report(state, mesh, measure(mesh, state.range(0) == 0));
}

// range(0): 0 = 190 mm spheroid (12 mm radius), 1 = fitted fish-like surface, 2 = the surface
// swept from samples/albifrons;
// range(1): threads; range(2): chord tolerance in nm (4200 = one SLA-50 layer; 1000 gives
// the ~2·10^5 triangles a real fish needs at one layer).
BENCHMARK(BM_OurPrintMesh)
    ->Args({2, 1, 4200})->Args({2, 2, 4200})
    ->Args({0, 1, 4200})->Args({0, 2, 4200})->Args({1, 1, 4200})->Args({1, 2, 4200})
    ->Args({0, 1, 1000})->Args({0, 2, 1000})->Args({1, 1, 1000})->Args({1, 2, 1000})
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OccIncrementalMesh)->Arg(2)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
