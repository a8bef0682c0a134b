// `bodymodel pose TRACKING.json --dof x=..,y=..,... [--scale S | --length MM] -o POSED.obj`:
// one pose of the tracking model (bodymodel::tracking) written as a mesh, with, when asked,
// its electrosensory tables and its wireframe drawn over a camera image.
// `bodymodel pose TRACKING.json --sequence FIELDS.csv -o DIR`: key fields read, interpolated to
// every field and filtered (bodymodel/tracking/dense_sequence.hpp), then every field posed and
// written by writePoseSequence (bodymodel/exporters/pose_sequence_writers.hpp). Only arguments
// and files live here; docs/tracking.md has the model, docs/sequences.md the sequences.
#include <fmt/format.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/exporters/pose_sequence_writers.hpp"
#include "bodymodel/importers/mesh_reader.hpp"
#include "bodymodel/recipe_options.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/tracking/camera.hpp"
#include "bodymodel/tracking/dense_sequence.hpp"
#include "bodymodel/tracking/dof_sequence.hpp"
#include "bodymodel/tracking/electrosensory.hpp"
#include "bodymodel/tracking/pose.hpp"
#include "bodymodel/tracking/tracking_json.hpp"
#include "commands.hpp"
#include "terminal_progress.hpp"

namespace bodymodel::app {
namespace {

namespace fs = std::filesystem;
using namespace bodymodel::tracking;

struct PoseArguments {
  std::string tracking;  // tracking.json
  std::string dof;       // "x=1,yaw=30,lateral=5": names of dofNames(), the others 0
  std::string scale;     // "1.1" or "length=1.1,width=1,height=0.9"
  std::optional<double> lengthMm;
  std::string mesh, grid;  // another grid mesh of the same body, and its LxA
  std::string output;      // the posed mesh (format by extension)
  std::string tables;      // folder for faces.csv and nodes.csv
  std::string camera, twoView, overlay, overlayOutput;
  std::string sequence;    // key fields (CSV); then `output` is a folder
  SequenceOptions sequenceOptions;
  bool noFilter = false;
  std::string sequenceMesh = "obj";  // per-field mesh format; "none" for none
  bool quiet = false;                // no progress on the terminal
};

const SourceLocation kCommandLine{"command line", 0, 0};

double parseNumber(const std::string& text, const std::string& what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throwInputError(kCommandLine, fmt::format("{}: '{}' is not a number", what, text));
  return v;
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) items.push_back(item);
  return items;
}

// "name=value,..." with names from `names`; each at most once.
std::vector<std::pair<std::string, double>> parseAssignments(const std::string& text, const std::string& option,
                                                             std::span<const std::string_view> names) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& item : splitCommas(text)) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    if (eq == std::string::npos)
      throwInputError(kCommandLine, fmt::format("{}: '{}' is not NAME=VALUE", option, item));
    if (std::find(names.begin(), names.end(), name) == names.end())
      throwInputError(kCommandLine, fmt::format("{}: no DOF or axis '{}'; expected some of {}", option, name, fmt::join(names, ", ")));
    for (const auto& [seen, value] : out)
      if (seen == name) throwInputError(kCommandLine, fmt::format("{}: '{}' is given twice", option, name));
    out.emplace_back(name, parseNumber(item.substr(eq + 1), fmt::format("{} {}", option, name)));
  }
  return out;
}

Dof parseDof(const std::string& text) {
  DofRow row = DofRow::Zero();
  const auto names = dofNames();
  for (const auto& [name, value] : parseAssignments(text, "--dof", names))
    row[std::find(names.begin(), names.end(), name) - names.begin()] = value;
  return dofFromRow(row);
}

Scale parseScale(const PoseArguments& a, const TrackingModel& model) {
  if (a.lengthMm) {
    if (!(*a.lengthMm > 0)) throwInputError(kCommandLine, fmt::format("--length must be a positive length in mm, found {}", *a.lengthMm));
    return uniformScale(*a.lengthMm / model.lengthMm);
  }
  if (a.scale.empty()) return {};
  if (a.scale.find('=') == std::string::npos) return uniformScale(parseNumber(a.scale, "--scale"));
  static constexpr std::string_view kAxes[] = {"length", "width", "height"};
  Scale s;
  for (const auto& [name, value] : parseAssignments(a.scale, "--scale", kAxes))
    (name == "length" ? s.length : name == "width" ? s.width : s.height) = value;
  return s;
}

ProjectionMatrix parseCamera(const std::string& text) {
  const auto items = splitCommas(text);
  if (items.size() != 12)
    throwInputError(kCommandLine, fmt::format("--camera: expected the 12 numbers of a 3x4 projection matrix, row by row, found {}",
                                              items.size()));
  ProjectionMatrix p;
  for (int i = 0; i < 12; ++i) p(i / 4, i % 4) = parseNumber(items[static_cast<std::size_t>(i)], "--camera");
  return p;
}

TwoViewCamera parseTwoView(const std::string& text) {
  const auto items = splitCommas(text);
  if (items.size() != 6)
    throwInputError(kCommandLine, fmt::format("--two-view: expected 6 numbers (side px/mm, side origin column, row, bottom px/mm, "
                                              "bottom origin column, row), found {}",
                                              items.size()));
  double v[6];
  for (int i = 0; i < 6; ++i) v[i] = parseNumber(items[static_cast<std::size_t>(i)], "--two-view");
  for (int i : {0, 3})
    if (!(v[i] > 0)) throwInputError(kCommandLine, fmt::format("--two-view: a view's scale must be positive px/mm, found {}", v[i]));
  TwoViewCamera c;
  c.side = {v[0], {v[1], v[2]}};
  c.bottom = {v[3], {v[4], v[5]}};
  return c;
}

// The model to pose: tracking.json's own mesh, or another grid mesh of the same body with
// tracking.json's rigid fraction.
TrackingModel loadModel(const PoseArguments& a) {
  TrackingModel model = readTrackingJson(fs::path(a.tracking));
  if (a.mesh.empty()) return model;
  if (a.grid.empty()) throwInputError(kCommandLine, "--mesh needs --grid LxA, the grid the mesh was made with (like 70x22)");
  const GridMeshOptions grid = parseGridSize(a.grid, kCommandLine);
  try {
    return makeTrackingModel(readMesh(a.mesh), grid, model.rigidFraction);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::Input || !e.where().empty()) throw;
    throwInputError({a.mesh, 0, 0}, e.message());
  }
}

// A whole sequence: everything that can fail on input (the CSV, the interpolation and filter,
// the model) is done before the first file is written.
void runSequence(const PoseArguments& a) {
  if (!a.dof.empty()) throwInputError(kCommandLine, "give --dof (one pose) or --sequence (a sequence of fields), not both");
  if (!a.tables.empty() || !a.overlay.empty()) throwInputError(kCommandLine, "--tables and --overlay are for one pose (--dof), not a sequence");
  SequenceOptions options = a.sequenceOptions;
  options.filter = !a.noFilter;
  const DofSequence keys = readDofSequence(fs::path(a.sequence), options.fieldRateHz);
  const DofSequence dense = denseDofSequence(keys, options);
  const TrackingModel model = loadModel(a);
  PoseSequenceOptions writing;
  writing.scale = parseScale(a, model);
  writing.fieldRate = options.fieldRateHz;
  writing.meshExtension = a.sequenceMesh == "none" ? std::string() : a.sequenceMesh;
  std::optional<TerminalProgress> terminal;
  if (progressOnTerminal(a.quiet)) {
    terminal.emplace();
    writing.onFieldWritten = [&terminal](std::size_t written, std::size_t total) {
      terminal->stageProgress("pose sequence", static_cast<double>(written) / static_cast<double>(total));
    };
    terminal->stageStarted("pose sequence");
  }
  const auto start = std::chrono::steady_clock::now();
  writePoseSequence(model, dense.fields, dense.dof, a.output, writing);
  if (terminal)
    terminal->stageFinished("pose sequence", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

void runPose(const PoseArguments& a) {
  if (!a.scale.empty() && a.lengthMm) throwInputError(kCommandLine, "give --scale or --length, not both");
  if (!a.sequence.empty()) return runSequence(a);
  if (a.dof.empty()) throwInputError(kCommandLine, "give the pose with --dof NAME=VALUE,... (or a sequence of fields with --sequence)");
  if (!a.overlay.empty() && ((a.camera.empty() && a.twoView.empty()) || a.overlayOutput.empty()))
    throwInputError(kCommandLine,
                    "--overlay needs --camera (the projection matrix) or --two-view, and --overlay-out (the image to write)");
  if (!a.camera.empty() && !a.twoView.empty()) throwInputError(kCommandLine, "give --camera or --two-view, not both");
  const Dof dof = parseDof(a.dof);
  const std::optional<ProjectionMatrix> camera = a.camera.empty() ? std::nullopt : std::optional(parseCamera(a.camera));
  const std::optional<TwoViewCamera> twoView = a.twoView.empty() ? std::nullopt : std::optional(parseTwoView(a.twoView));
  const TrackingModel model = loadModel(a);
  const Scale scale = parseScale(a, model);
  const Mesh posed = poseMesh(model, dof, scale);
  // Everything that can fail on input is done before the first file is written.
  std::optional<RgbImage> image;
  if (!a.overlay.empty()) {
    image = readPng(a.overlay);
    if (camera)
      drawWireframe(*image, posed, *camera);
    else
      drawWireframe(*image, posed, *twoView);
  }
  MeshWriteOptions options;
  options.specimen = "bodymodel pose of " + fs::path(a.tracking).filename().string();
  writeMesh(posed, a.output, options);
  if (!a.tables.empty()) {
    std::error_code ec;
    fs::create_directories(a.tables, ec);
    if (ec) throwIoError(a.tables, "cannot create the folder for the tables: " + ec.message());
    const ElectrosensoryTables tables = electrosensoryTables(model, posed.vertices);
    writeTextFile(fs::path(a.tables) / "faces.csv", tableCsv(tables.faces));
    writeTextFile(fs::path(a.tables) / "nodes.csv", tableCsv(tables.nodes));
  }
  if (image) writePng(*image, a.overlayOutput);
}

}  // namespace

void addPoseCommand(CLI::App& app) {
  auto a = std::make_shared<PoseArguments>();
  auto* sub = app.add_subcommand("pose", "pose the tracking model of a build by its 8 DOF and write the posed mesh");
  sub->add_option("TRACKING", a->tracking, "tracking.json of a build")->required();
  sub->add_option("--dof", a->dof,
                  "the pose: x,y,z (snout, mm), yaw,pitch,roll (degrees), lateral,dv (tail tip bends, mm) as NAME=VALUE "
                  "pairs, like x=10,yaw=30,lateral=5; unnamed DOF are 0");
  sub->add_option("--scale", a->scale, "scale before posing: S for all axes, or length=..,width=..,height=.. (default 1)");
  sub->add_option("--length", a->lengthMm, "scale uniformly to this body length, mm (instead of --scale)");
  sub->add_option("--mesh", a->mesh, "pose this grid mesh of the same build instead (like high-70x22.obj); needs --grid");
  sub->add_option("--grid", a->grid, "the --mesh's grid, LxA (like 70x22)");
  sub->add_option("-o,--output", a->output, "the posed mesh: .obj .ply .off .stl .3mf .gltf .glb (with --sequence: a folder)")->required();
  sub->add_option("--sequence", a->sequence,
                  "key fields as CSV (field or time, then x,y,z,yaw,pitch,roll,lateral,dv): every field between them is "
                  "interpolated, filtered and posed into the -o folder (docs/sequences.md)");
  sub->add_flag("--no-filter", a->noFilter, "with --sequence: interpolate only, no zero-phase Butterworth filter");
  sub->add_option("--filter-order", a->sequenceOptions.order, "with --sequence: Butterworth order (default 5)");
  sub->add_option("--corner-hz", a->sequenceOptions.cornerHz, "with --sequence: the filter's corner frequency, Hz (default 6)");
  sub->add_option("--field-rate", a->sequenceOptions.fieldRateHz, "with --sequence: fields per second (default 59.94)");
  sub->add_option("--sequence-mesh", a->sequenceMesh,
                  "with --sequence: format of the one mesh per field (obj ply off stl 3mf gltf glb, or none; default obj)");
  sub->add_flag("--quiet", a->quiet, "no progress on the terminal (a long --sequence shows it otherwise)");
  sub->add_option("--tables", a->tables, "write the posed mesh's electrosensory tables faces.csv and nodes.csv into this folder");
  sub->add_option("--camera", a->camera, "3x4 projection matrix (pixels from mm), 12 numbers row by row, comma-separated");
  sub->add_option("--two-view", a->twoView,
                  "instead of --camera, the rig's two orthographic views in one frame: side px/mm, column, row of the origin, "
                  "then the same for the bottom view (6 numbers, comma-separated)");
  sub->add_option("--overlay", a->overlay, "PNG image to draw the posed wireframe over, through --camera or --two-view");
  sub->add_option("--overlay-out", a->overlayOutput, "where the PNG with the wireframe goes");
  sub->callback([a] { runPose(*a); });
}

}  // namespace bodymodel::app
