#include "bodymodel/body_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <mutex>
#include <thread>

#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/parallel.hpp"

namespace bodymodel {
namespace {

// The order stages are listed in, whatever order concurrent ones finish in.
constexpr std::string_view kStageOrder[] = {"read",          "curves",        "correction",    "dorsal correction", "sweep",
                                            "point deviation", "solid",
                                            "low mesh",      "high mesh",     "print mesh", "validate low",
                                            "validate high", "validate print"};

std::size_t stageRank(std::string_view stage) {
  const auto it = std::find(std::begin(kStageOrder), std::end(kStageOrder), stage);
  return static_cast<std::size_t>(it - std::begin(kStageOrder));
}

// Times stages and tells the progress sink; safe to use from concurrent stages.
class StageClock {
 public:
  StageClock(std::vector<StageTiming>& timings, ProgressSink* progress) : timings_(timings), progress_(progress) {}

  template <class F>
  auto run(std::string_view stage, F&& work) {
    if (progress_) progress_->stageStarted(stage);
    const auto start = std::chrono::steady_clock::now();
    auto result = work();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    {
      const std::lock_guard lock(mutex_);
      timings_.push_back({std::string(stage), ms});
    }
    if (progress_) progress_->stageFinished(stage, ms);
    return result;
  }

 private:
  std::vector<StageTiming>& timings_;
  ProgressSink* progress_;
  std::mutex mutex_;
};

// A tolerance that is not met: a warning with its figures, or with `strict` an error.
void toleranceMissed(BodyModel& m, bool strict, const std::string& what) {
  if (strict) throwGeometryError(what + " (--strict makes this an error)");
  m.warnings.push_back({{}, what});
}

// The surface must stay inside the rails' span: past it, it bulges ahead of the snout or
// behind the tail tip (a fold at a pole).
void checkSurfaceSpan(BodyModel& m, bool strict) {
  const BodySurface& s = m.surface;
  if (s.beyondRailsMm <= s.toleranceMm) return;
  toleranceMissed(m, strict, fmt::format("the surface reaches {:.3f} mm past the rails' span along the body, over the tolerance of "
                                         "{:.3f} mm (tolerances.surface_mm): it bulges beyond the snout or the tail tip; a section "
                                         "closer to that end holds it in", s.beyondRailsMm, s.toleranceMm));
}

void checkSurfaceTolerance(BodyModel& m, bool strict) {
  const BodySurface& s = m.surface;
  if (s.withinTolerance()) return;
  toleranceMissed(m, strict,
                  fmt::format("the surface reproduces the faired curves within {:.3f} mm and its swept grid within {:.3f} mm, "
                              "over the tolerance of {:.3f} mm (tolerances.surface_mm) after every refinement ({}x{} control "
                              "points); the sections may change too abruptly",
                              s.curveMaxMm, s.gridFitMaxMm, s.toleranceMm, s.controlPointsAround, s.controlPointsAlong));
}

void checkPrintTolerance(BodyModel& m, bool strict) {
  const PrintMesh& p = m.print.mesh;
  if (p.max_chord_mm <= p.tolerance_mm) return;
  toleranceMissed(m, strict, fmt::format("the print mesh lies up to {:.5f} mm from the surface, over its chord tolerance of "
                                         "{:.5f} mm (tolerances.print_mm)", p.max_chord_mm, p.tolerance_mm));
}

void requirePrintable(const BodyModel& m) {
  if (const auto problem = printMeshProblem(m)) throw Error(ErrorKind::Geometry, *problem, printMeshProblemSource(m));
}

GridMeshResult gridMesh(StageClock& clock, const Geom_BSplineSurface& surface, const GridMeshOptions& grid,
                        std::string_view name) {
  GridMeshResult r;
  r.grid = grid;
  r.mesh = clock.run(fmt::format("{} mesh", name), [&] { return makeGridMesh(surface, grid); });
  r.validation = clock.run(fmt::format("validate {}", name), [&] { return validateMesh(r.mesh); });
  return r;
}

// The points' deviation, the solid, the grid meshes and the print mesh depend only on the
// surface: all but the print mesh and its self-intersection test, the longest, run beside it.
void buildMeshesAndSolid(BodyModel& m, StageClock& clock, int threads, bool requireValidPrint, bool strict) {
  const Geom_BSplineSurface& surface = *m.surface.surface;
  auto side = [&] {
    m.surface.raw = clock.run("point deviation", [&] { return measureDeviation(surface, m.curves); });
    m.solid = clock.run("solid", [&] { return makeBodySolid(m.surface.surface); });
    m.low = gridMesh(clock, surface, m.recipe.low, "low");
    m.high = gridMesh(clock, surface, m.recipe.high, "high");
  };
  std::future<void> sideTask =
      std::async(threads > 1 ? std::launch::async : std::launch::deferred, side);
  try {
    PrintMeshOptions printOptions = m.recipe.print;
    printOptions.threads = threads;  // the side task is short: the print mesh takes every thread
    m.print.mesh = clock.run("print mesh", [&] { return makePrintMesh(surface, printOptions); });
    MeshValidationOptions check;
    check.threads = threads;
    m.print.validation = clock.run("validate print", [&] { return validateMesh(m.print.mesh.mesh, check); });
  } catch (...) {
    sideTask.wait();  // the side task uses `m`: let it finish before the model goes away
    throw;
  }
  sideTask.get();
  if (requireValidPrint) requirePrintable(m);
  checkPrintTolerance(m, strict);
}

}  // namespace

SourceLocation printMeshProblemSource(const BodyModel& m) {
  const MeshValidation& v = m.print.validation;
  if (!v.selfIntersectionAt || m.curves.sections.empty()) return {};
  const auto nearest = std::min_element(m.curves.sections.begin(), m.curves.sections.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.stationMm - v.selfIntersectionAt->x()) < std::abs(b.stationMm - v.selfIntersectionAt->x());
  });
  return nearest->source;
}

std::optional<std::string> printMeshProblem(const BodyModel& m) {
  const MeshValidation& v = m.print.validation;
  if (v.closed && v.parts == 1 && v.degenerateFaces == 0 && !v.selfIntersecting && v.orientedOutward) return std::nullopt;
  std::string where;
  if (v.selfIntersecting && v.selfIntersectionAt) {
    // The angle around the body axis through the centroid of the print mesh's vertices within
    // 1 mm of that station: 0° dorsal, 90° the fish's right (+y), 180° ventral.
    const Eigen::Vector3d p = *v.selfIntersectionAt;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& q : m.print.mesh.mesh.vertices)
      if (std::abs(q.x() - p.x()) < 1.0) centre += q, ++count;
    if (count > 0) centre /= count;
    double angle = std::atan2(p.y() - centre.y(), p.z() - centre.z()) * 180.0 / M_PI;
    if (angle < 0.0) angle += 360.0;
    const SourceLocation section = printMeshProblemSource(m);
    where = fmt::format(": it intersects itself near x = {:.2f} mm of the body's {:.2f} mm, {:.0f}° around the body (0° dorsal, "
                        "90° the fish's right, 180° ventral); the surface folds there{}",
                        p.x(), m.curves.bodyLengthMm, angle,
                        section.empty() ? std::string() : fmt::format(", next to the section at {}", section.str()));
  }
  return fmt::format("the print mesh cannot be printed{} (closed {}, parts {}, degenerate faces {}, self-intersecting {}, outward {})",
                     where, v.closed, v.parts, v.degenerateFaces, v.selfIntersecting, v.orientedOutward);
}

double BodyModel::timing(std::string_view stage) const {
  for (const auto& t : timings)
    if (t.stage == stage) return t.milliseconds;
  return 0.0;
}


BodyModel buildBodyModel(DigitizedSession session, const Recipe& recipe, const BuildOptions& options, ProgressSink* progress) {
  validate(recipe);
  BodyModel m;
  m.recipe = recipe;
  m.session = std::move(session);
  StageClock clock(m.timings, progress);
  const int threads = resolveThreads(options.threads);
  CurveModelOptions curveOptions = recipe.curves;
  curveOptions.threads = threads;
  curveOptions.units = recipe.input.units;
  if (const auto set = recipe.origins.find("input.units"); set != recipe.origins.end() && set->second.line > 0)
    curveOptions.unitsSource = set->second;  // a recipe line; from the command line the session is named
  m.curves = clock.run("curves", [&] { return buildCurveSet(m.session, curveOptions); });
  m.warnings = m.curves.warnings;
  if (options.correctCurves) {
    m.correction = clock.run("correction", [&] { return options.correctCurves(m.curves, m.warnings); });
    m.correction->applied = recipe.photos.correct;
    if (recipe.photos.correct) applyCorrection(m.curves, m.correction->correction);
  } else if (recipe.photos.lateral) {
    m.warnings.push_back({{}, "the lateral photo is not used: the curves are swept as digitized (bodymodel::build runs the "
                              "correction against it; buildBodyModel alone does not read photos)"});
  }
  if (options.correctCurvesDorsal) {
    m.dorsalCorrection = clock.run("dorsal correction", [&] { return options.correctCurvesDorsal(m.curves, m.warnings); });
    m.dorsalCorrection->applied = recipe.photos.correct;
    if (recipe.photos.correct) applyWidthCorrection(m.curves, m.dorsalCorrection->correction);
  } else if (recipe.photos.dorsal) {
    m.warnings.push_back({{}, "the dorsal photo is not used: the lateral bend and the width are not corrected (bodymodel::build "
                              "runs the correction against it; buildBodyModel alone does not read photos)"});
  }
  if (options.stopAfter != BuildStage::Curves) {
    SweepOptions sweepOptions = recipe.sweep;
    sweepOptions.threads = threads;
    // With every stage to run, the digitized points are measured against the surface beside
    // the meshes (stage "point deviation"); `check` stops after the sweep and waits for them.
    sweepOptions.measurePoints = options.stopAfter == BuildStage::Sweep;
    m.surface = clock.run("sweep", [&] { return sweepSurface(m.curves, sweepOptions); });
    checkSurfaceTolerance(m, options.strict);
    checkSurfaceSpan(m, options.strict);
    if (options.stopAfter == BuildStage::All)
      buildMeshesAndSolid(m, clock, threads, options.requireValidPrintMesh, options.strict);
  }
  std::stable_sort(m.timings.begin(), m.timings.end(),
                   [](const StageTiming& a, const StageTiming& b) { return stageRank(a.stage) < stageRank(b.stage); });
  return m;
}

}  // namespace bodymodel
