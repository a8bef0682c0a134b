// `bodymodel simulate`: a simulated cast session of a known body, with its ground truth.
// Writes session.txt, recipe.toml, truth.json, truth.obj and photo-lateral.png into -o DIR,
// all or nothing (bodymodel::OutputFolder).
#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/exporters/output_folder.hpp"
#include "bodymodel/exporters/session_writer.hpp"
#include "bodymodel/simulate/photo_render.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/simulate/truth_json.hpp"
#include "commands.hpp"

namespace bodymodel::app {
namespace {

struct SimulateArgs {
  std::string species = "albifrons";
  std::string output;
  SimulateOptions options;
  bool unlabelled = false;
  bool noPhoto = false;
};

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throwIoError(path.string(), "cannot open for writing");
  out << text;
  out.flush();
  if (!out) throwIoError(path.string(), "write failed");
}

std::string recipeToml(const SimulateOptions& o, bool withPhoto) {
  // Tolerance: the simulated digitizer accuracy (kept above the file's rounding when noise is 0).
  const double tolerance = std::max(o.noiseMm, 0.01);
  std::string text = fmt::format(
      "specimen = \"Apteronotus albifrons (simulated cast, seed {})\"\n"
      "\n[input]\nfiles = [\"session.txt\"]\nunits = \"{}\"             # mm | cm | in\n"
      "up = \"auto\"              # or a digitizer-frame axis like \"+z\"\n",
      o.seed, o.units);
  if (withPhoto) text += "\n[photos]\nlateral = \"photo-lateral.png\"\ngrid_mm = 10.0\n";
  text += fmt::format("\n[tolerances]\ndigitizer_mm = {}\n", tolerance);
  text += "\n[outputs]\nlow = \"15x6\"\nhigh = \"70x22\"\n";
  return text;
}

void runSimulate(const SimulateArgs& args) {
  if (args.species != "albifrons")
    throwInputError({}, "unknown species '" + args.species + "': expected albifrons");
  if (args.output.empty()) throwInputError({}, "simulate needs an output folder: -o DIR");
  SimulateOptions options = args.options;
  options.labelled = !args.unlabelled;
  const SimulatedCast cast = simulateCast(options);  // validates the options

  OutputFolder folder(args.output);
  const auto& dir = folder.staging();
  SessionTextOptions text;
  text.decimals = options.units == "in" ? 4 : 3;
  text.labelled = options.labelled;
  writeMicroScribeText(cast.session, dir / "session.txt", text);
  writeText(dir / "recipe.toml", recipeToml(options, !args.noPhoto));

  const ParametricBody body(cast.body);
  const TruthFiles files;
  MeshWriteOptions meshOptions;
  meshOptions.specimen = "Apteronotus albifrons truth body (bodymodel simulate)";
  writeObj(body.mesh(files.meshLongitudinal, files.meshAround), dir / files.mesh, meshOptions);

  std::optional<PhotoTruth> photoTruth;
  if (!args.noPhoto) {
    PhotoRenderOptions photoOptions;
    photoOptions.seed = options.seed;
    const LateralPhoto photo = renderLateralPhoto(body.lateralOutline(), photoOptions);
    PhotoTruth t;
    t.width = photo.width;
    t.height = photo.height;
    t.pxPerMm = photoOptions.pxPerMm;
    t.gridMm = photoOptions.gridMm;
    t.bodyToGrid = photo.bodyToGrid;
    t.gridToPixel = photo.gridToPixel;
    t.bodyToPixel = photo.bodyToPixel;
    writePng(photo, dir / t.file);
    photoTruth = t;
  }
  writeText(dir / "truth.json", simulationTruthJson(cast, files, photoTruth));
  folder.commit();
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* sub = app.add_subcommand("simulate", "write a simulated cast session with its ground truth, reference photo and recipe");
  sub->add_option("--species", args->species, "species of the truth body (albifrons)");
  sub->add_option("--seed", args->options.seed, "random seed (default 1)");
  sub->add_option("--sections", args->options.sectionCount, "number of cross-sections, 2..60 (default 15)");
  sub->add_option("--noise-mm", args->options.noiseMm, "3-D RMS digitizer noise in mm (default 0.2)");
  sub->add_option("--units", args->options.units, "file units: mm or in (default mm)");
  sub->add_option("--bend-mm", args->options.bendMm, "dorso-ventral trunk bend of the cast: tail tip moves this far (default 0)");
  sub->add_option("--distension", args->options.distension, "abdominal distension, fraction of body height (default 0)");
  sub->add_flag("--unlabelled", args->unlabelled, "no label lines: curves separated by blank lines only");
  sub->add_flag("--shuffle", args->options.shuffleCurves, "write the curves in a random (seeded) order");
  sub->add_flag("--no-photo", args->noPhoto, "do not render photo-lateral.png");
  sub->add_option("-o,--output", args->output, "output folder (replaced atomically)")->required();
  sub->callback([args] { runSimulate(*args); });
}

}  // namespace bodymodel::app
