#include "bodymodel/exporters/outputs.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <future>
#include <memory>
#include <atomic>
#include <exception>
#include <numeric>
#include <thread>
#include <nlohmann/json.hpp>

#include "bodymodel/exporters/cad_writers.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "bodymodel/exporters/report.hpp"
#include "bodymodel/exporters/validation_json.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/tracking/electrosensory.hpp"
#include "bodymodel/tracking/model_from_build.hpp"
#include "bodymodel/tracking/tracking_json.hpp"
#include "bodymodel/version.hpp"
#include "bodymodel/warning_summary.hpp"
#include "curve_points_json.hpp"
#include "input_checksums.hpp"
#include "written_file_check.hpp"

namespace bodymodel {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// One file of the output folder: its manifest entry, how to write it, and how to check it.
struct PlannedOutput {
  std::string path;     // relative to the folder
  json entry;           // as listed in manifest.json (from the model in memory)
  double work = 0.0;    // about how long it takes, in triangles written (for the order of writing)
  std::function<void(const fs::path& file)> write;
  // Reads the written file back and throws an Io error naming it when it is not what was meant;
  // returns what gives the entry's fields as found in the file (counts and validation of a
  // mesh), to be called once every file was checked.
  std::function<std::function<json()>(const fs::path& file)> verify;
};

// A check that adds no fields to the entry.
template <typename Check>
std::function<std::function<json()>(const fs::path&)> plainCheck(Check check) {
  return [check](const fs::path& file) {
    check(file);
    return std::function<json()>([] { return json::object(); });
  };
}

bool triangleFormat(OutputFormat format) {
  return format == OutputFormat::Stl || format == OutputFormat::StlAscii || format == OutputFormat::ThreeMf ||
         format == OutputFormat::Gltf || format == OutputFormat::Glb;
}

// The faces a file of `format` holds: triangles in triangle formats, the mesh's faces otherwise.
std::size_t facesHeld(const MeshValidation& v, OutputFormat format) { return triangleFormat(format) ? v.triangles : v.faces; }

// How a mesh file is checked: read back, compared with `mesh`, its counts and validation taken
// from what it holds.
std::function<std::function<json()>(const fs::path&)> meshFileCheck(const Mesh& mesh, const MeshValidation& inMemory) {
  return [&mesh, &inMemory](const fs::path& file) {
    const Mesh written = detail::readWrittenMesh(file);
    detail::expectSameMesh(written, mesh, file);
    const MeshValidation v = detail::writtenMeshValidation(written, mesh, inMemory);
    return std::function<json()>([v] {
      return json{{"faces", v.faces}, {"vertices", v.vertices}, {"validation", validationJson(v)}};
    });
  };
}

// About as long as writing this many triangles: the solid's STEP or IGES (measured on the sample).
constexpr double kCadWork = 40000;

std::string fileName(const std::string& stem, OutputFormat format) {
  if (format == OutputFormat::StlAscii) return stem + "-ascii.stl";
  return stem + "." + toString(format);
}

MeshWriteOptions meshOptions(const BodyModel& m, OutputFormat format, int threads) {
  MeshWriteOptions o;
  o.threads = threads;
  o.specimen = m.recipe.specimenName();
  o.stlBinary = format != OutputFormat::StlAscii;
  return o;
}

void planGrid(std::vector<PlannedOutput>& plan, const BodyModel& m, const GridMeshResult& g, const char* name, int threads) {
  const std::string stem = fmt::format("{}-{}x{}", name, g.grid.stations, g.grid.around);
  for (OutputFormat f : m.recipe.formats) {
    if (!isMeshFormat(f)) continue;
    const std::string path = fileName(stem, f);
    json entry{{"path", path}, {"kind", "grid-mesh"}, {"format", toString(f)}, {"faces", facesHeld(g.validation, f)},
               {"vertices", g.validation.vertices}, {"grid", {g.grid.stations, g.grid.around}},
               {"validation", validationJson(g.validation)}};
    plan.push_back({path, std::move(entry), static_cast<double>(g.validation.triangles),
                    [&m, &g, f, threads](const fs::path& file) { writeMesh(g.mesh, file, meshOptions(m, f, threads)); },
                    meshFileCheck(g.mesh, g.validation)});
    if (f == OutputFormat::Gltf) {  // the buffer the .gltf refers to, written and checked with it
      const std::string buffer = fs::path(path).replace_extension(".bin").string();
      plan.push_back({buffer, json{{"path", buffer}, {"kind", "buffer"}, {"format", "bin"}, {"of", path}}, 0.0,
                      [](const fs::path&) {}, plainCheck([](const fs::path&) {})});
    }
  }
}

void planPrint(std::vector<PlannedOutput>& plan, const BodyModel& m, int threads) {
  const MeshValidation& v = m.print.validation;
  for (OutputFormat f : {OutputFormat::Stl, OutputFormat::StlAscii, OutputFormat::ThreeMf}) {
    if (!m.recipe.formats.count(f)) continue;
    const std::string path = fileName("print", f);
    json entry{{"path", path}, {"kind", "print-mesh"}, {"format", toString(f)}, {"faces", facesHeld(v, f)},
               {"vertices", v.vertices}, {"validation", validationJson(v)}};
    plan.push_back({path, std::move(entry), static_cast<double>(v.triangles),
                    [&m, f, threads](const fs::path& file) { writeMesh(m.print.mesh.mesh, file, meshOptions(m, f, threads)); },
                    meshFileCheck(m.print.mesh.mesh, m.print.validation)});
  }
}

void planSolid(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  const CadWriteOptions cad{m.recipe.specimenName()};
  if (m.recipe.formats.count(OutputFormat::Step))
    plan.push_back({"surface.step",
                    json{{"path", "surface.step"}, {"kind", "surface"}, {"format", "step"}, {"volume_mm3", m.solid.volumeMm3}},
                    kCadWork, [&m, cad](const fs::path& file) { writeStep(m.solid.exchangeSolid, file, cad); },
                    plainCheck(detail::checkWrittenStep)});
  if (m.recipe.formats.count(OutputFormat::Iges))
    plan.push_back({"surface.igs",
                    json{{"path", "surface.igs"}, {"kind", "surface"}, {"format", "iges"}, {"volume_mm3", m.solid.volumeMm3}},
                    kCadWork, [&m, cad](const fs::path& file) { writeIges(m.solid.solid, file, cad); },
                    plainCheck(detail::checkWrittenIges)});
}

// tracking.json: the poseable model of the low grid mesh (bodymodel::tracking).
void planTracking(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  const tracking::TrackingModel model = tracking::makeTrackingModel(m, m.low);
  std::string text = tracking::trackingJson(model, m.recipe.specimenName());
  json entry{{"path", "tracking.json"}, {"kind", "tracking-model"}, {"format", "json"},
             {"grid", {model.grid.stations, model.grid.around}}, {"body_length_mm", model.lengthMm},
             {"rigid_length_mm", model.rigidLengthMm}};
  plan.push_back({"tracking.json", std::move(entry), 0.0, [text](const fs::path& file) { writeTextFile(file, text); },
                  plainCheck([text](const fs::path& file) { detail::checkWrittenText(file, text); })});
}

// The electrosensory tables of the high grid mesh at rest (what a boundary-element code reads):
// HIGH-faces.csv and HIGH-nodes.csv. A posed field's tables come from `bodymodel pose --tables`.
void planElectrosensoryTables(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  const tracking::TrackingModel model = tracking::makeTrackingModel(m, m.high);
  const tracking::ElectrosensoryTables tables = tracking::electrosensoryTables(model);
  const std::string stem = fmt::format("high-{}x{}", model.grid.stations, model.grid.around);
  const std::pair<const char*, const std::vector<tracking::SurfaceSample>*> kinds[] = {{"faces", &tables.faces},
                                                                                     {"nodes", &tables.nodes}};
  for (const auto& [kind, rows] : kinds) {
    const std::string path = stem + "-" + kind + ".csv";
    auto text = std::make_shared<const std::string>(tracking::tableCsv(*rows));
    plan.push_back({path,
                    json{{"path", path}, {"kind", "electrosensory-table"}, {"format", "csv"}, {"mesh", stem}, {"rows", kind},
                         {"count", rows->size()}},
                    0.0, [text](const fs::path& file) { writeTextFile(file, *text); },
                    plainCheck([text](const fs::path& file) { detail::checkWrittenText(file, *text); })});
  }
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

json curveList(const CurveSet& curves) {
  json list = json::array();
  list.push_back(curveJson(curves.dorsalRail, false));
  list.push_back(curveJson(curves.ventralRail, false));
  for (const auto& s : curves.sections) list.push_back(curveJson(s, true));
  return list;
}

// At most this many lines go to warnings.txt: the counts by kind are complete, and a longer
// list is read by no one (a warning on each of 10 million points made 947 MB).
constexpr std::size_t kWarningFileLines = 10000;

// The warnings as manifest.json and curves.json hold them: every one up to a few dozen;
// beyond, the counts by kind with the first lines of each, and the file with the rest.
// curves.json carries the count only then, so that it stays as it was for a usual session.
void putWarnings(json& doc, const WarningSummary& s, bool alwaysCount) {
  doc["warnings"] = s.listed;
  if (alwaysCount || !s.complete) doc["warning_count"] = s.total;
  if (s.complete) return;
  json kinds = json::array();
  for (const auto& k : s.kinds) kinds.push_back({{"kind", k.kind}, {"count", k.count}, {"first", k.first}});
  doc["warning_kinds"] = kinds;
  doc["warnings_file"] = "warnings.txt";
}

std::string warningsText(const Warnings& warnings) {
  std::string text;
  for (std::size_t i = 0; i < std::min(warnings.size(), kWarningFileLines); ++i) text += warnings[i].str() + "\n";
  if (warnings.size() > kWarningFileLines)
    text += fmt::format("... and {} more warnings ({} in all; manifest.json counts them by kind)\n",
                        warnings.size() - kWarningFileLines, warnings.size());
  return text;
}

void planWarnings(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  if (summariseWarnings(m.warnings).complete) return;
  auto text = std::make_shared<const std::string>(warningsText(m.warnings));
  plan.push_back({"warnings.txt",
                  json{{"path", "warnings.txt"}, {"kind", "warnings"}, {"format", "text"}, {"warnings", m.warnings.size()},
                       {"lines", std::min(m.warnings.size(), kWarningFileLines)}},
                  0.0, [text](const fs::path& file) { writeTextFile(file, *text); },
                  plainCheck([text](const fs::path& file) { detail::checkWrittenText(file, *text); })});
}

void planCorrection(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  if (!m.correction) return;
  const std::string text = correctionsCsv(m);
  plan.push_back({"corrections.csv",
                  json{{"path", "corrections.csv"}, {"kind", "corrections"}, {"format", "csv"}, {"stations", m.correction->table.size()}},
                  0.0, [text](const fs::path& file) { writeTextFile(file, text); },
                  plainCheck([text](const fs::path& file) { detail::checkWrittenText(file, text); })});
  if (m.correction->figurePng.empty()) return;
  auto png = std::make_shared<const std::string>(m.correction->figurePng);
  plan.push_back({"correction.png",
                  json{{"path", "correction.png"}, {"kind", "correction-figure"}, {"format", "png"}, {"bytes", png->size()}}, 0.0,
                  [png](const fs::path& file) { writeTextFile(file, *png); },
                  plainCheck([png](const fs::path& file) { detail::checkWrittenText(file, *png); })});
}

// What the manifest says of either photo's correction (PhotoCorrection, DorsalPhotoCorrection):
// the photo, whether anything was applied, its registration and uncertainty, the largest move.
template <class Correction>
json photoCorrectionJson(const Correction& c) {
  return {{"photo", c.photo},
          {"applied", c.applied && c.correction.any()},
          {"registration", {{"scale", c.registrationScale}, {"rms_mm", c.registrationRmsMm}, {"mirrored_rms_mm", c.mirroredRmsMm},
                            {"photo_length_mm", c.photoLengthMm}}},
          {"uncertainty_mm", {{"photo", c.correction.photoToleranceMm}, {"calibration_rms", c.calibrationRmsMm},
                              {"silhouette", c.silhouetteAccuracyMm}, {"comparison", c.correction.toleranceMm},
                              {"tilt_rad", c.correction.tiltUncertainty}}},
          {"max_move_mm", c.applied ? c.correction.maxMoveMm : 0.0}};
}

template <class Correction>
json parallaxJson(const Correction& c) {
  return c.cameraHeightMm ? json{{"camera_height_mm", *c.cameraHeightMm}, {"lift_mm", c.liftMm}} : json(nullptr);
}

json correctionJson(const BodyModel& m) {
  const PhotoCorrection& c = *m.correction;
  json stations = json::array();
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const CorrectionStation& s = c.table[i];
    stations.push_back({{"section", m.curves.sections[i].name}, {"x_mm", s.xMm}, {"dorsal_measured_mm", s.measuredDorsalMm},
                        {"ventral_measured_mm", s.measuredVentralMm}, {"dorsal_mm", s.dorsalMm}, {"ventral_mm", s.ventralMm},
                        {"midline_offset_mm", s.midlineOffsetMm}, {"scale_above", s.scaleAbove}, {"scale_below", s.scaleBelow},
                        {"tolerance_mm", s.toleranceMm}, {"applied", c.applied && s.applied}});
  }
  json out = photoCorrectionJson(c);
  out["parallax"] = parallaxJson(c);
  out["figure"] = c.figurePng.empty() ? json(nullptr) : json("correction.png");
  out["stations"] = stations;
  return out;
}

// The top photo's correction: corrections-dorsal.csv and correction-dorsal.png.
void planDorsalCorrection(std::vector<PlannedOutput>& plan, const BodyModel& m) {
  if (!m.dorsalCorrection) return;
  const std::string text = dorsalCorrectionsCsv(m);
  plan.push_back({"corrections-dorsal.csv",
                  json{{"path", "corrections-dorsal.csv"}, {"kind", "corrections"}, {"format", "csv"},
                       {"stations", m.dorsalCorrection->table.size()}},
                  0.0, [text](const fs::path& file) { writeTextFile(file, text); },
                  plainCheck([text](const fs::path& file) { detail::checkWrittenText(file, text); })});
  if (m.dorsalCorrection->figurePng.empty()) return;
  auto png = std::make_shared<const std::string>(m.dorsalCorrection->figurePng);
  plan.push_back({"correction-dorsal.png",
                  json{{"path", "correction-dorsal.png"}, {"kind", "correction-figure"}, {"format", "png"}, {"bytes", png->size()}},
                  0.0, [png](const fs::path& file) { writeTextFile(file, *png); },
                  plainCheck([png](const fs::path& file) { detail::checkWrittenText(file, *png); })});
}

json dorsalCorrectionJson(const BodyModel& m) {
  const DorsalPhotoCorrection& c = *m.dorsalCorrection;
  json stations = json::array();
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const WidthStation& s = c.table[i];
    stations.push_back({{"section", m.curves.sections[i].name}, {"x_mm", s.xMm}, {"right_measured_mm", s.measuredRightMm},
                        {"left_measured_mm", s.measuredLeftMm}, {"right_mm", s.rightMm}, {"left_mm", s.leftMm},
                        {"midline_offset_mm", s.midlineOffsetMm}, {"width_scale", s.widthScale}, {"tilt_deg", s.tiltDeg},
                        {"tolerance_mm", s.toleranceMm}, {"applied", c.applied && s.applied}});
  }
  json out = photoCorrectionJson(c);
  out["max_tilt_deg"] = c.applied ? c.correction.maxTiltDeg : 0.0;
  out["parallax"] = parallaxJson(c);
  out["figure"] = c.figurePng.empty() ? json(nullptr) : json("correction-dorsal.png");
  out["stations"] = stations;
  return out;
}

std::vector<PlannedOutput> plan(const BodyModel& m, int threads) {
  // The tracking model, the electrosensory tables and points.json (the longest to plan) are made
  // beside the rest.
  const std::launch launch = threads > 1 ? std::launch::async : std::launch::deferred;
  const auto planned = [&m](void (*planner)(std::vector<PlannedOutput>&, const BodyModel&)) {
    std::vector<PlannedOutput> t;
    planner(t, m);
    return t;
  };
  std::future<std::vector<PlannedOutput>> tracking = std::async(launch, planned, planTracking);
  std::future<std::vector<PlannedOutput>> tables = std::async(launch, planned, planElectrosensoryTables);
  std::future<std::string> pointsText = std::async(launch, [&m] { return detail::pointsJson(m); });
  std::vector<PlannedOutput> p;
  planGrid(p, m, m.low, "low", threads);
  planGrid(p, m, m.high, "high", threads);
  planPrint(p, m, threads);
  planSolid(p, m);
  planWarnings(p, m);
  planCorrection(p, m);
  planDorsalCorrection(p, m);
  const std::string curves = curvesJson(m);
  const std::string points = pointsText.get();
  p.push_back({"curves.json",
               json{{"path", "curves.json"}, {"kind", "curves"}, {"format", "json"}, {"curves", m.curves.sections.size() + 2}},
               0.0, [curves](const fs::path& file) { writeTextFile(file, curves); },
               plainCheck([curves](const fs::path& file) { detail::checkWrittenText(file, curves); })});
  p.push_back({"points.json",
               json{{"path", "points.json"}, {"kind", "points"}, {"format", "json"}, {"curves", m.curves.sections.size() + 2}},
               0.0, [points](const fs::path& file) { writeTextFile(file, points); },
               plainCheck([points](const fs::path& file) { detail::checkWrittenText(file, points); })});
  for (auto* outputs : {&tracking, &tables})
    for (PlannedOutput& o : outputs->get()) p.push_back(std::move(o));
  return p;
}

json qualityJson(const BodyModel& m) {
  const SurfaceDeviation& raw = m.surface.raw;
  json q;
  q["rms_mm"] = raw.rmsMm;
  q["max_mm"] = raw.maxMm;
  q["points"] = raw.points;
  q["surface_to_curves_max_mm"] = m.surface.curveMaxMm;
  q["surface_to_swept_grid_max_mm"] = m.surface.gridFitMaxMm;
  q["surface_tolerance_mm"] = m.surface.toleranceMm;
  q["surface_within_tolerance"] = m.surface.withinTolerance();
  q["surface_beyond_rails_mm"] = m.surface.beyondRailsMm;
  json curves = json::array();
  for (const auto& c : raw.curves)
    curves.push_back({{"curve", c.curve}, {"role", toString(c.role)}, {"points", c.points}, {"rms_mm", c.rmsMm}, {"max_mm", c.maxMm}});
  q["curves"] = curves;
  json worst = json::array();
  for (const auto& w : raw.worst) worst.push_back({{"source", w.source.str()}, {"curve", w.curve}, {"distance_mm", w.distanceMm}});
  q["worst_points"] = worst;
  const MeshValidation& v = m.print.validation;
  q["print"] = {{"max_chord_mm", m.print.mesh.max_chord_mm}, {"tolerance_mm", m.print.mesh.tolerance_mm},
                {"within_tolerance", m.print.mesh.max_chord_mm <= m.print.mesh.tolerance_mm}, {"watertight", v.closed},
                {"parts", v.parts}, {"degenerate_faces", v.degenerateFaces}, {"self_intersecting", v.selfIntersecting},
                {"triangles", v.triangles}, {"volume_mm3", v.volume ? *v.volume : 0.0}, {"area_mm2", v.area}};
  q["solid"] = {{"volume_mm3", m.solid.volumeMm3}, {"area_mm2", m.solid.areaMm2}};
  return q;
}

// Asks the disk to take the file now, so that it works while the other files are written and
// the fsync of the commit has little left to wait for.
void startWriteback(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // the commit's fsync reports what is wrong
  ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  ::close(fd);
}

// Writes and checks every output in `dir` on up to `threads` threads, the longest first, each
// thread taking the next file when it is done with one. The files do not depend on the order.
// When writes fail, the error of the first failing output in plan order is thrown. Returns the
// manifest entries, completed from the files as written.
std::vector<json> writeConcurrently(const std::vector<PlannedOutput>& outputs, const fs::path& dir, int threads,
                                    const std::function<void(const fs::path&)>& afterEachWrite) {
  std::vector<std::size_t> order(outputs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return outputs[a].work > outputs[b].work; });
  std::vector<std::exception_ptr> failures(outputs.size());
  std::vector<std::function<json()>> found(outputs.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next++) < order.size();) {
      const PlannedOutput& o = outputs[order[k]];
      try {
        const fs::path file = dir / o.path;
        o.write(file);
        if (afterEachWrite) afterEachWrite(file);
        found[order[k]] = o.verify(file);
        startWriteback(file);
      } catch (...) {
        failures[order[k]] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(outputs.size())); ++t) helpers.emplace_back(work);
  work();
  for (auto& h : helpers) h.join();
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
  std::vector<json> entries;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    entries.push_back(outputs[k].entry);
    const json fields = found[k]();
    for (const auto& [key, value] : fields.items()) entries.back()[key] = value;
  }
  return entries;
}

double roundedMs(double ms) { return std::round(ms * 10) / 10; }

}  // namespace

std::string correctionsCsv(const BodyModel& m) {
  if (!m.correction) return {};
  const PhotoCorrection& c = *m.correction;
  std::string text = "section,x_mm,dorsal_measured_mm,ventral_measured_mm,dorsal_mm,ventral_mm,midline_offset_mm,scale_above,"
                     "scale_below,tolerance_mm,applied\n";
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const CorrectionStation& s = c.table[i];
    std::string name;
    for (char ch : m.curves.sections[i].name) name += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    text += fmt::format("\"{}\",{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.4f},{}\n", name, s.xMm,
                        s.measuredDorsalMm, s.measuredVentralMm, s.dorsalMm, s.ventralMm, s.midlineOffsetMm, s.scaleAbove,
                        s.scaleBelow, s.toleranceMm, c.applied && s.applied ? "yes" : "no");
  }
  return text;
}

std::string dorsalCorrectionsCsv(const BodyModel& m) {
  if (!m.dorsalCorrection) return {};
  const DorsalPhotoCorrection& c = *m.dorsalCorrection;
  std::string text = "section,x_mm,right_measured_mm,left_measured_mm,right_mm,left_mm,midline_offset_mm,width_scale,tilt_deg,"
                     "tolerance_mm,applied\n";
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const WidthStation& s = c.table[i];
    std::string name;
    for (char ch : m.curves.sections[i].name) name += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    text += fmt::format("\"{}\",{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.3f},{:.4f},{}\n", name, s.xMm, s.measuredRightMm,
                        s.measuredLeftMm, s.rightMm, s.leftMm, s.midlineOffsetMm, s.widthScale, s.tiltDeg, s.toleranceMm,
                        c.applied && s.applied ? "yes" : "no");
  }
  return text;
}

std::string curvesJson(const BodyModel& m) {
  json doc{{"body_length_mm", m.curves.bodyLengthMm}, {"curves", curveList(m.curves)}};
  putWarnings(doc, summariseWarnings(m.warnings), false);
  return doc.dump(2) + "\n";
}

namespace {

std::string manifestText(const BodyModel& m, const std::vector<json>& entries, double writeMs) {
  json outputs = json::array();
  for (const auto& entry : entries) outputs.push_back(entry);
  outputs.push_back({{"path", "report.html"}, {"kind", "report"}, {"format", "html"}});  // written from the others
  json inputs = json::array();
  for (const auto& p : m.recipe.input.files) inputs.push_back(p.string());
  json timings = json::object();
  for (const auto& t : m.timings) timings[t.stage] = roundedMs(t.milliseconds);
  timings["write"] = roundedMs(writeMs);
  json manifest;
  manifest["specimen"] = m.recipe.specimenName();
  manifest["tool"] = fmt::format("bodymodel {}", versionString());
  manifest["inputs"] = inputs;
  manifest["input_checksums"] = detail::inputChecksums(m);
  manifest["units"] = "mm";
  manifest["frame"] = "body: origin at the snout tip, +x toward the tail tip, +z dorsal, +y the fish's right";
  manifest["body_length_mm"] = m.curves.bodyLengthMm;
  manifest["surface"] = {{"control_points", {m.surface.controlPointsAround, m.surface.controlPointsAlong}},
                         {"stations_v", m.surface.stations}};
  manifest["outputs"] = outputs;
  manifest["quality"] = qualityJson(m);
  if (m.correction) manifest["correction"] = correctionJson(m);
  if (m.dorsalCorrection) manifest["correction_dorsal"] = dorsalCorrectionJson(m);
  putWarnings(manifest, summariseWarnings(m.warnings), true);
  manifest["timings_ms"] = timings;
  return manifest.dump(2) + "\n";
}

}  // namespace

std::string manifestJson(const BodyModel& m, double writeMs) {
  std::vector<json> entries;
  for (const auto& o : plan(m, resolveThreads(0))) entries.push_back(o.entry);
  return manifestText(m, entries, writeMs);
}

void refuseUnprintableModel(const BodyModel& m, const fs::path& dir, const WriteOptions& options) {
  const auto problem = printMeshProblem(m);
  if (!problem) return;
  const fs::path output = fs::weakly_canonical(fs::absolute(dir));
  std::string kept;
  if (!output.filename().empty() && output.filename() != "." && output.filename() != "..") {
    const fs::path failed = output.parent_path() / (output.filename().string() + ".failed");
    writeOutputs(m, failed, options);
    kept = fmt::format("; everything made is in {} to look at (print.stl shows where, manifest.json has the figures)", failed.string());
  }
  throw Error(ErrorKind::Geometry, *problem + kept + "; nothing was written to " + dir.string(), printMeshProblemSource(m));
}

std::optional<std::vector<std::string>> earlierBuildOutput(const fs::path& folder) {
  std::ifstream in(folder / "manifest.json", std::ios::binary);
  if (!in) return std::nullopt;
  const json manifest = json::parse(in, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object() || !manifest.contains("tool") || !manifest["tool"].is_string() ||
      manifest["tool"].get<std::string>().rfind("bodymodel ", 0) != 0 || !manifest.contains("outputs") ||
      !manifest["outputs"].is_array())
    return std::nullopt;
  std::vector<std::string> files{"manifest.json"};
  for (const auto& o : manifest["outputs"]) {
    if (!o.is_object() || !o.contains("path") || !o["path"].is_string()) continue;
    const fs::path path = o["path"].get<std::string>();
    if (path.has_parent_path() || path.filename() != path) continue;  // only plain names in the folder itself
    files.push_back(path.string());
    if (path.extension() == ".gltf") files.push_back(fs::path(path).replace_extension(".bin").string());
  }
  return files;
}

std::vector<std::string> writeOutputs(const BodyModel& m, const fs::path& dir, const WriteOptions& options) {
  if (!m.surface.surface || m.solid.solid.IsNull() || m.print.mesh.mesh.faces.empty())
    throw Error(ErrorKind::Internal, "writeOutputs needs a body model that ran every stage (BuildStage::All)");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<PlannedOutput> outputs = plan(m, resolveThreads(options.threads));
  OutputFolderOptions folderOptions;
  folderOptions.force = options.force;
  folderOptions.inputs = m.recipe.input.files;
  if (!m.recipe.file.empty()) folderOptions.inputs.push_back(m.recipe.file);
  for (const auto& photo : {m.recipe.photos.lateral, m.recipe.photos.dorsal})
    if (photo) folderOptions.inputs.push_back(*photo);
  folderOptions.earlierOutput = earlierBuildOutput;
  folderOptions.onCommitStep = options.onCommitStep;
  OutputFolder folder(dir, folderOptions);
  const fs::path staging = folder.staging();
  std::vector<json> entries;
  try {
    entries = writeConcurrently(outputs, staging, resolveThreads(options.threads), options.afterEachWrite);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string manifest = manifestText(m, entries, ms);
    writeTextFile(staging / "manifest.json", manifest);
    if (options.afterEachWrite) options.afterEachWrite(staging / "manifest.json");
    detail::checkWrittenText(staging / "manifest.json", manifest);
    // From the files just written, as `bodymodel report` makes it again.
    const std::string report = reportHtml(staging, options.threads);
    writeTextFile(staging / "report.html", report);
    if (options.afterEachWrite) options.afterEachWrite(staging / "report.html");
    detail::checkWrittenText(staging / "report.html", report);
  } catch (const Error& e) {
    // Name the file the user asked for, not the staging folder it was being written in.
    const std::string where = e.where().file;
    if (e.kind() != ErrorKind::Io || where.rfind(staging.string(), 0) != 0) throw;
    throwIoError((dir / fs::path(where).lexically_relative(staging)).string(), e.message());
  }
  folder.commit("manifest.json");
  std::vector<std::string> paths;
  for (const auto& o : outputs) paths.push_back(o.path);
  paths.push_back("report.html");
  paths.push_back("manifest.json");
  return paths;
}

}  // namespace bodymodel
