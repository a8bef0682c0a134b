// `bodymodel build INPUT... -o DIR`: the whole pipeline. Reads the session, builds the curve
// model, sweeps the surface and its solid, tessellates the grid meshes and the print mesh,
// validates every mesh, and writes everything plus manifest.json into DIR atomically.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "bodymodel/body_solid.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/exporters/cad_writers.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/importers/recipe_reader.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "bodymodel/print_mesh.hpp"
#include "bodymodel/sweep.hpp"
#include "commands.hpp"
#include "inputs.hpp"
#include "validation_json.hpp"

namespace bodymodel::app {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct BuildArguments {
  InputArguments input;
  std::string output = "out";
  std::optional<std::string> low, high;
  std::optional<double> printTolerance, surfaceTolerance;
  std::optional<std::size_t> printTriangles;
  bool maintainHeight = false;
  int jobs = 2;
  bool quiet = false, verbose = false;
};

class Stages {
 public:
  explicit Stages(bool verbose) : verbose_(verbose) {}
  template <class F>
  auto run(const char* name, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    if (verbose_) fmt::print(stderr, "{} ...\n", name);
    auto result = f();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timings_[name] = std::round(ms * 10) / 10;
    if (verbose_) fmt::print(stderr, "{} done in {:.1f} ms\n", name, ms);
    return result;
  }
  json timings() const { return timings_; }

 private:
  bool verbose_;
  json timings_ = json::object();
};

json qualityJson(const BodySurface& body) {
  json q;
  q["rms_mm"] = body.raw.rmsMm;
  q["max_mm"] = body.raw.maxMm;
  q["points"] = body.raw.points;
  q["surface_to_curves_max_mm"] = body.curveMaxMm;
  q["surface_to_swept_grid_max_mm"] = body.gridFitMaxMm;
  json curves = json::array();
  for (const auto& c : body.raw.curves)
    curves.push_back({{"curve", c.curve}, {"role", toString(c.role)}, {"points", c.points}, {"rms_mm", c.rmsMm}, {"max_mm", c.maxMm}});
  q["curves"] = curves;
  json worst = json::array();
  for (const auto& w : body.raw.worst) worst.push_back({{"source", w.source.str()}, {"curve", w.curve}, {"distance_mm", w.distanceMm}});
  q["worst_points"] = worst;
  return q;
}

json curveJson(const FairedCurve& c, bool section) {
  json j{{"name", c.name}, {"role", toString(c.role)}, {"source", c.source.str()}, {"points", c.points.size()},
         {"length_mm", c.lengthMm}, {"closure_gap_mm", c.closureGapMm}, {"fair_rms_mm", c.fairRmsMm}, {"fair_max_mm", c.fairMaxMm},
         {"worst_point", c.worstPoint.str()}};
  if (section) {
    j["station_x_mm"] = c.stationMm;
    j["dorsal_gap_mm"] = c.dorsal.traceGapMm;
    j["ventral_gap_mm"] = c.ventral.traceGapMm;
  }
  return j;
}

std::set<std::string> meshFormats(const Recipe& r) {
  static const std::set<std::string> mesh = {"obj", "ply", "off", "stl", "stl-ascii", "3mf", "gltf", "glb"};
  std::set<std::string> out;
  for (const auto& f : r.formats)
    if (mesh.count(f)) out.insert(f);
  return out;
}

// Writes a JSON document; a failed write is an io error naming the file (never a silent stub).
void writeJson(const fs::path& path, const json& document) {
  std::ofstream out(path);
  out << document.dump(2) << "\n";
  out.flush();
  if (!out) throwIoError(path.string(), "cannot write the file");
}

fs::path fileFor(const std::string& stem, const std::string& format) {
  if (format == "stl-ascii") return stem + "-ascii.stl";
  return stem + "." + format;
}

void runBuild(const BuildArguments& a) {
  Stages stages(a.verbose);
  Recipe recipe = resolveRecipe(a.input);
  const SourceLocation cli{"command line", 0, 0};
  if (a.low) recipe.low = parseGridSize(*a.low, cli);
  if (a.high) recipe.high = parseGridSize(*a.high, cli);
  if (a.printTolerance) {
    if (!(*a.printTolerance > 0)) throwInputError(cli, "--print-tolerance must be a positive number of mm");
    recipe.printMm = *a.printTolerance;
  }
  if (a.surfaceTolerance) {
    if (!(*a.surfaceTolerance > 0)) throwInputError(cli, "--surface-tolerance must be a positive number of mm");
    recipe.surfaceMm = *a.surfaceTolerance;
  }
  if (a.printTriangles) recipe.printTriangles = *a.printTriangles;
  if (a.maintainHeight) recipe.maintainHeight = true;
  if (a.jobs < 1) throwInputError(cli, "--jobs must be at least 1");
  const std::string specimen = recipe.specimen.empty() ? "bodymodel specimen" : recipe.specimen;

  const DigitizedSession session = stages.run("read", [&] { return readSession(recipe); });
  const CurveSet curves = stages.run("curves", [&] { return buildCurveSet(session, curveModelOptions(recipe)); });
  const BodySurface body = stages.run("sweep", [&] { return sweepSurface(curves, sweepOptions(recipe)); });
  const BodySolid solid = stages.run("solid", [&] { return makeBodySolid(body.surface); });
  const Mesh low = stages.run("low mesh", [&] { return makeGridMesh(*body.surface, {recipe.low.stations, recipe.low.around}); });
  const Mesh high = stages.run("high mesh", [&] { return makeGridMesh(*body.surface, {recipe.high.stations, recipe.high.around}); });
  PrintMeshOptions printOptions;
  printOptions.maxChordMm = recipe.printMm;
  printOptions.targetTriangles = recipe.printTriangles;
  printOptions.threads = std::min(a.jobs, 2);
  const PrintMesh print = stages.run("print mesh", [&] { return makePrintMesh(*body.surface, printOptions); });
  const MeshValidation lowCheck = stages.run("validate low", [&] { return validateMesh(low); });
  const MeshValidation highCheck = stages.run("validate high", [&] { return validateMesh(high); });
  const MeshValidation printCheck = stages.run("validate print", [&] { return validateMesh(print.mesh); });
  if (!printCheck.closed || printCheck.parts != 1 || printCheck.degenerateFaces != 0 || printCheck.selfIntersecting ||
      !printCheck.orientedOutward)
    throw Error(ErrorKind::Internal, fmt::format("the print mesh failed validation: closed {}, parts {}, degenerate faces {}, "
                                                 "self-intersecting {}, outward {}", printCheck.closed, printCheck.parts,
                                                 printCheck.degenerateFaces, printCheck.selfIntersecting, printCheck.orientedOutward));

  json warnings = json::array();
  for (const auto& w : curves.warnings) warnings.push_back(w.str());
  if (recipe.photoLateral || recipe.photoDorsal)
    warnings.push_back("reference photos are not used yet: the correction stage is not built; the curves are swept as digitized");

  OutputFolder folder(a.output);
  const fs::path dir = folder.staging();
  json outputs = json::array();
  stages.run("write", [&] {
    MeshWriteOptions mo;
    mo.specimen = specimen;
    const auto formats = meshFormats(recipe);
    auto gridOutputs = [&](const Mesh& m, const MeshValidation& v, const GridSize& g, const std::string& stem) {
      for (const auto& f : formats) {
        const fs::path file = fileFor(stem, f);
        MeshWriteOptions o = mo;
        o.stlBinary = f != "stl-ascii";
        writeMesh(m, dir / file, o);
        outputs.push_back({{"path", file.string()}, {"kind", "grid-mesh"}, {"format", f}, {"faces", v.faces}, {"vertices", v.vertices},
                           {"grid", {g.stations, g.around}}, {"validation", validationJson(v)}});
      }
    };
    gridOutputs(low, lowCheck, recipe.low, fmt::format("low-{}x{}", recipe.low.stations, recipe.low.around));
    gridOutputs(high, highCheck, recipe.high, fmt::format("high-{}x{}", recipe.high.stations, recipe.high.around));
    for (const std::string f : {"stl", "stl-ascii", "3mf"}) {
      if (!formats.count(f)) continue;
      const fs::path file = fileFor("print", f);
      MeshWriteOptions o = mo;
      o.stlBinary = f != "stl-ascii";
      writeMesh(print.mesh, dir / file, o);
      outputs.push_back({{"path", file.string()}, {"kind", "print-mesh"}, {"format", f}, {"faces", printCheck.faces},
                         {"vertices", printCheck.vertices}, {"validation", validationJson(printCheck)}});
    }
    const bool step = std::find(recipe.formats.begin(), recipe.formats.end(), "step") != recipe.formats.end();
    const bool iges = std::find(recipe.formats.begin(), recipe.formats.end(), "iges") != recipe.formats.end();
    if (step) {
      writeStep(solid.solid, dir / "surface.step", {specimen});
      outputs.push_back({{"path", "surface.step"}, {"kind", "surface"}, {"format", "step"}, {"volume_mm3", solid.volumeMm3}});
    }
    if (iges) {
      writeIges(solid.solid, dir / "surface.igs", {specimen});
      outputs.push_back({{"path", "surface.igs"}, {"kind", "surface"}, {"format", "iges"}, {"volume_mm3", solid.volumeMm3}});
    }
    json curveList = json::array();
    curveList.push_back(curveJson(curves.dorsalRail, false));
    curveList.push_back(curveJson(curves.ventralRail, false));
    for (const auto& s : curves.sections) curveList.push_back(curveJson(s, true));
    writeJson(dir / "curves.json", json{{"body_length_mm", curves.bodyLengthMm}, {"curves", curveList}, {"warnings", warnings}});
    outputs.push_back({{"path", "curves.json"}, {"kind", "curves"}, {"format", "json"}, {"curves", curveList.size()}});
    return 0;
  });

  json quality = qualityJson(body);
  quality["print"] = {{"max_chord_mm", print.max_chord_mm}, {"tolerance_mm", print.tolerance_mm}, {"watertight", printCheck.closed},
                      {"parts", printCheck.parts}, {"degenerate_faces", printCheck.degenerateFaces},
                      {"self_intersecting", printCheck.selfIntersecting}, {"triangles", printCheck.triangles},
                      {"volume_mm3", printCheck.volume ? *printCheck.volume : 0.0}, {"area_mm2", printCheck.area}};
  quality["solid"] = {{"volume_mm3", solid.volumeMm3}, {"area_mm2", solid.areaMm2}};
  json manifest;
  manifest["specimen"] = specimen;
  manifest["tool"] = "bodymodel 0.1.0";
  json inputs = json::array();
  for (const auto& p : recipe.inputs) inputs.push_back(p.string());
  manifest["inputs"] = inputs;
  manifest["units"] = "mm";
  manifest["frame"] = "body: origin at the snout tip, +x toward the tail tip, +z dorsal, +y the fish's right";
  manifest["body_length_mm"] = curves.bodyLengthMm;
  manifest["surface"] = {{"control_points", {body.controlPointsAround, body.controlPointsAlong}}, {"stations_v", body.stations}};
  manifest["outputs"] = outputs;
  manifest["quality"] = quality;
  manifest["warnings"] = warnings;
  manifest["timings_ms"] = stages.timings();
  writeJson(dir / "manifest.json", manifest);
  folder.commit();
  if (!a.quiet) {
    fmt::print("{}: {} outputs in {}\n", specimen, outputs.size() + 1, a.output);
    fmt::print("  surface: {}x{} control points; raw points to surface RMS {:.3f} mm, max {:.3f} mm\n", body.controlPointsAround,
               body.controlPointsAlong, body.raw.rmsMm, body.raw.maxMm);
    fmt::print("  low {}x{}: {} faces, {} nodes; high {}x{}: {} faces, {} nodes\n", recipe.low.stations, recipe.low.around,
               lowCheck.faces, lowCheck.vertices, recipe.high.stations, recipe.high.around, highCheck.faces, highCheck.vertices);
    fmt::print("  print: {} triangles, max chord {:.5f} mm, watertight {}, {} part(s), volume {:.1f} mm3\n", printCheck.triangles,
               print.max_chord_mm, printCheck.closed ? "yes" : "no", printCheck.parts, printCheck.volume ? *printCheck.volume : 0.0);
    for (const auto& w : warnings) fmt::print("  warning: {}\n", w.get<std::string>());
  }
}

}  // namespace

void addBuildCommand(CLI::App& app) {
  auto a = std::make_shared<BuildArguments>();
  auto* sub = app.add_subcommand("build", "run the whole pipeline: surface, solid, grid meshes, print mesh, manifest");
  addInputOptions(*sub, a->input);
  sub->add_option("-o,--output", a->output, "output folder (replaced atomically; default ./out)");
  sub->add_option("--low", a->low, "low-resolution grid LxA (default 15x6)");
  sub->add_option("--high", a->high, "high-resolution grid LxA (default 70x22)");
  sub->add_option("--print-tolerance", a->printTolerance, "print mesh chord tolerance, mm (default 0.0042)");
  sub->add_option("--print-triangles", a->printTriangles, "print mesh triangle budget instead of a tolerance (within 1 %)");
  sub->add_option("--surface-tolerance", a->surfaceTolerance, "sweep: surface reproduces the curves within this, mm (default 0.05)");
  sub->add_flag("--maintain-height", a->maintainHeight, "sweep: scale sections by the rail spacing in height only");
  sub->add_option("--jobs", a->jobs, "worker threads (default 2)");
  sub->add_flag("--quiet", a->quiet, "print nothing on success");
  sub->add_flag("--verbose", a->verbose, "show progress and per-stage timings");
  sub->callback([a] { runBuild(*a); });
}

}  // namespace bodymodel::app
