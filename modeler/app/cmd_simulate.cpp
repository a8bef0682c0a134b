// `bodymodel simulate`: a simulated cast session of a known body, with its ground truth.
// Writes session.txt, recipe.toml, truth.json, truth.obj and photo-lateral.png (with
// --photo-dorsal also photo-dorsal.png, the fish seen from above) into -o DIR, all or nothing
// (bodymodel::OutputFolder).
#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bodymodel/error.hpp"
#include "bodymodel/text_file.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/simulate/truth_json.hpp"
#include "commands.hpp"

namespace bodymodel::app {
namespace {

constexpr const char* kDorsalPhotoFile = "photo-dorsal.png";

struct SimulateArgs {
  std::string output;
  SimulateOptions options;
  bool unlabelled = false;
  bool noPhoto = false;
  bool dorsalPhoto = false;     // also the top photo, photo-dorsal.png (photos.dorsal in the recipe)
  double cameraHeightMm = 0.0;  // > 0: the photo taken from this height, with its parallax
  bool force = false;
};

// The files of a simulation, when `folder` holds an earlier one (its truth.json says so).
std::optional<std::vector<std::string>> earlierSimulation(const std::filesystem::path& folder) {
  std::ifstream in(folder / "truth.json", std::ios::binary);
  if (!in) return std::nullopt;
  const auto truth = nlohmann::json::parse(in, nullptr, false);
  const bool simulation = truth.is_object() && truth.contains("format") && truth["format"].is_string() &&
                          truth["format"].get<std::string>() == "bodymodel simulation truth";
  if (!simulation) return std::nullopt;
  const TruthFiles files;
  return std::vector<std::string>{"session.txt", "recipe.toml", "truth.json", files.mesh, PhotoTruth{}.file, kDorsalPhotoFile};
}

std::string speciesName(const std::string& species) {
  if (species == "eel") return "eel";
  if (species == "stout") return "stout fish";
  return "Apteronotus albifrons";
}

std::string recipeToml(const SimulateOptions& o, bool withPhoto, bool withDorsalPhoto, double cameraHeightMm) {
  // Tolerance: the simulated digitizer accuracy (kept above the file's rounding when noise is 0).
  const double tolerance = std::max(o.noiseMm, 0.01);
  std::string text = fmt::format(
      "specimen = \"{} (simulated cast, seed {})\"\n"
      "\n[input]\nfiles = [\"session.txt\"]\nunits = \"{}\"             # mm | cm | in\n"
      "up = \"auto\"              # or a digitizer-frame axis like \"+z\"\n",
      speciesName(o.species), o.seed, o.units);
  if (withPhoto) text += "\n[photos]\nlateral = \"photo-lateral.png\"\n";
  if (withPhoto && withDorsalPhoto) text += fmt::format("dorsal = \"{}\"\n", kDorsalPhotoFile);
  if (withPhoto) text += "grid_mm = 10.0\n";
  if (withPhoto && cameraHeightMm > 0.0) text += fmt::format("camera_height_mm = {}\n", cameraHeightMm);
  text += fmt::format("\n[tolerances]\ndigitizer_mm = {}\n", tolerance);
  text += "\n[outputs]\nlow = \"15x6\"\nhigh = \"70x22\"\n";
  return text;
}

// A photo of the undistorted fish (lateral: photo-lateral.png; dorsal: photo-dorsal.png, seen from
// above) written into `dir`, and its truth.
PhotoTruth writePhoto(const ParametricBody& body, const SimulatedCast& cast, PhotoView view, double cameraHeightMm,
                      const std::filesystem::path& dir) {
  PhotoRenderOptions photoOptions;
  photoOptions.seed = cast.options.seed;
  photoOptions.cameraHeightMm = cameraHeightMm;
  fitGridToBody(photoOptions, cast.body);
  const bool lateral = view == PhotoView::Lateral;
  const LateralPhoto photo = lateral ? renderLateralPhoto(body, photoOptions) : renderDorsalPhoto(body, photoOptions);
  PhotoTruth t;
  if (!lateral) t.file = kDorsalPhotoFile;
  t.view = view;
  t.width = photo.width;
  t.height = photo.height;
  t.channels = photo.channels;
  t.bitDepth = photo.bitDepth;
  t.pxPerMm = photoOptions.pxPerMm;
  t.gridMm = photoOptions.gridMm;
  t.bodyToGrid = photo.bodyToGrid;
  t.gridToPixel = photo.gridToPixel;
  t.bodyToPixel = photo.bodyToPixel;
  t.lens = photo.lens;
  t.cameraHeightMm = photo.cameraHeightMm;
  t.liftMm = photo.liftMm;
  t.nadirGridMm = photo.nadirGridMm;
  if (cameraHeightMm > 0.0) {  // the outline as the camera sees it, every few points (keeps truth.json small)
    const std::size_t step = std::max<std::size_t>(1, photo.outlinePx.size() / 400);
    for (std::size_t i = 0; i < photo.outlinePx.size(); i += step) t.outlinePx.push_back(photo.outlinePx[i]);
  } else {
    const std::vector<Eigen::Vector2d> outline = lateral ? body.lateralOutline(200) : body.dorsalOutline(200);  // enough for a check
    for (const auto& p : outline) t.outlinePx.push_back(photo.bodyToImage(p));
  }
  writePng(photo, dir / t.file);
  return t;
}

void runSimulate(const SimulateArgs& args) {
  if (args.output.empty()) throwInputError({}, "simulate needs an output folder: -o DIR");
  SimulateOptions options = args.options;
  options.labelled = !args.unlabelled;
  const SimulatedCast cast = simulateCast(options);  // validates the options

  OutputFolderOptions folderOptions;
  folderOptions.force = args.force;
  folderOptions.earlierOutput = earlierSimulation;
  OutputFolder folder(args.output, folderOptions);
  const auto& dir = folder.staging();
  SessionTextOptions text;
  text.decimals = options.units == "in" ? 4 : 3;
  text.labelled = options.labelled;
  writeMicroScribeText(cast.session, dir / "session.txt", text);
  writeTextFile(dir / "recipe.toml", recipeToml(options, !args.noPhoto, args.dorsalPhoto, args.cameraHeightMm));

  const ParametricBody body(cast.body);
  const TruthFiles files;
  MeshWriteOptions meshOptions;
  meshOptions.specimen = speciesName(options.species) + " truth body (bodymodel simulate)";
  writeObj(body.mesh(files.meshLongitudinal, files.meshAround), dir / files.mesh, meshOptions);

  std::optional<PhotoTruth> photoTruth, dorsalTruth;
  if (!args.noPhoto) {
    photoTruth = writePhoto(body, cast, PhotoView::Lateral, args.cameraHeightMm, dir);
    if (args.dorsalPhoto) dorsalTruth = writePhoto(body, cast, PhotoView::Dorsal, args.cameraHeightMm, dir);
  }
  writeTextFile(dir / "truth.json", simulationTruthJson(cast, files, photoTruth, dorsalTruth));
  folder.commit("truth.json");
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* sub = app.add_subcommand("simulate", "write a simulated cast session with its ground truth, reference photo and recipe");
  sub->add_option("--species", args->options.species, "species of the truth body: albifrons, eel or stout (default albifrons)");
  sub->add_option("--seed", args->options.seed, "random seed, a whole number >= 0 (default 1)")
      ->check(CLI::Validator(
          [](std::string& text) {
            return text.find_first_not_of("0123456789") == std::string::npos && !text.empty() ? std::string()
                                                                                               : "expected a whole number >= 0, found " + text;
          },
          "SEED"));
  sub->add_option("--sections", args->options.sectionCount, "number of cross-sections, 2..60 (default 15)");
  sub->add_option("--noise-mm", args->options.noiseMm, "3-D RMS digitizer noise in mm (default 0.2)");
  sub->add_option("--units", args->options.units, "file units: mm or in (default mm)");
  sub->add_option("--bend-mm", args->options.bendMm, "dorso-ventral trunk bend of the cast: tail tip moves this far (default 0)");
  sub->add_option("--lateral-bend-mm", args->options.lateralBendMm, "lateral trunk bend of the cast: tail tip moves this far to the fish's right (default 0)");
  sub->add_option("--distension", args->options.distension, "abdominal distension, fraction of body height (default 0)");
  sub->add_option("--width-change", args->options.widthChange,
                  "the cast's width changed over the trunk by this fraction at most, -0.3..0.3 (default 0)");
  sub->add_flag("--unlabelled", args->unlabelled, "no label lines: curves separated by blank lines only");
  sub->add_flag("--shuffle", args->options.shuffleCurves, "write the curves in a random (seeded) order");
  sub->add_flag("--no-photo", args->noPhoto, "do not render photo-lateral.png");
  sub->add_flag("--photo-dorsal", args->dorsalPhoto,
                "also render photo-dorsal.png, the undistorted fish seen from above (photos.dorsal in the recipe)")
      ->excludes("--no-photo");
  sub->add_option("--camera-height", args->cameraHeightMm,
                  "photograph from this height above the grid, mm, with its parallax (the recipe says so); default: none")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", args->output, "output folder: new, empty or an earlier simulation (all or nothing)")->required();
  sub->add_flag("--force", args->force, "write into a non-empty folder that is no earlier simulation (its other files are kept)");
  sub->callback([args] { runSimulate(*args); });
}

}  // namespace bodymodel::app
