// `bodymodel build INPUT... -o DIR`: the whole pipeline (bodymodel::build), then every output
// into DIR atomically (bodymodel::writeOutputs). Only arguments and printing live here.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/pipeline.hpp"
#include "bodymodel/warning_summary.hpp"
#include "commands.hpp"
#include "inputs.hpp"
#include "terminal_progress.hpp"

namespace bodymodel::app {
namespace {

struct BuildArguments {
  InputArguments input;
  std::string output = "out";
  int jobs = 0;
  bool quiet = false, verbose = false;
  bool force = false;
  bool strict = false;
};

// --verbose: each stage as it starts and ends, on stderr.
class StderrProgress : public ProgressSink {
 public:
  void stageStarted(std::string_view stage) override {
    const std::lock_guard lock(mutex_);
    fmt::print(stderr, "{} ...\n", stage);
  }
  void stageFinished(std::string_view stage, double ms) override {
    const std::lock_guard lock(mutex_);
    fmt::print(stderr, "{} done in {:.1f} ms\n", stage, ms);
  }

 private:
  std::mutex mutex_;
};

void printSummary(const BodyModel& m, std::size_t files, const std::string& dir) {
  const auto& low = m.low.validation;
  const auto& high = m.high.validation;
  const auto& print = m.print.validation;
  fmt::print("{}: {} outputs in {}\n", m.recipe.specimenName(), files, dir);
  fmt::print("  surface: {}x{} control points; raw points to surface RMS {:.3f} mm, max {:.3f} mm\n",
             m.surface.controlPointsAround, m.surface.controlPointsAlong, m.surface.raw.rmsMm, m.surface.raw.maxMm);
  fmt::print("  low {}x{}: {} faces, {} nodes; high {}x{}: {} faces, {} nodes\n", m.low.grid.stations, m.low.grid.around,
             low.faces, low.vertices, m.high.grid.stations, m.high.grid.around, high.faces, high.vertices);
  fmt::print("  print: {} triangles, max chord {:.5f} mm, watertight {}, {} part(s), volume {:.1f} mm3\n", print.triangles,
             m.print.mesh.max_chord_mm, print.closed ? "yes" : "no", print.parts, print.volume ? *print.volume : 0.0);
  const WarningSummary warnings = summariseWarnings(m.warnings);
  for (const auto& line : warningReport(warnings)) fmt::print("  {}\n", line);
  if (!warnings.complete) fmt::print("  the warnings one by one: {}\n", (std::filesystem::path(dir) / "warnings.txt").string());
}

void runBuild(const BuildArguments& a) {
  // --verbose: every stage; otherwise on a terminal the stages that take a while.
  StderrProgress verbose;
  std::optional<TerminalProgress> terminal;
  ProgressSink* progress = a.verbose ? &verbose : nullptr;
  if (!a.verbose && progressOnTerminal(a.quiet)) progress = &terminal.emplace();
  BuildOptions options;
  options.threads = a.jobs;
  options.strict = a.strict;
  options.requireValidPrintMesh = false;  // checked below, to keep what was made
  const BodyModel model = build(resolveRecipe(a.input), options, progress);
  WriteOptions write;
  write.threads = a.jobs;
  write.force = a.force;
  // A print mesh that cannot be printed is no output; what was made goes beside it, so that
  // the user can look at the fold (print.stl) and the figures (manifest.json).
  refuseUnprintableModel(model, a.output, write);
  if (progress) progress->stageStarted("write");
  const auto start = std::chrono::steady_clock::now();
  const auto files = writeOutputs(model, a.output, write);
  if (progress) progress->stageFinished("write", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  terminal.reset();  // the status line is gone before the summary
  if (!a.quiet) printSummary(model, files.size(), a.output);
  // Quiet means no summary, not no warnings: those go to stderr.
  if (a.quiet) {
    const WarningSummary warnings = summariseWarnings(model.warnings);
    for (const auto& line : warningReport(warnings)) fmt::print(stderr, "{}\n", line);
    if (!warnings.complete) fmt::print(stderr, "the warnings one by one: {}\n", (std::filesystem::path(a.output) / "warnings.txt").string());
  }
  std::fflush(stdout);
}

}  // namespace

void addBuildCommand(CLI::App& app) {
  auto a = std::make_shared<BuildArguments>();
  auto* sub = app.add_subcommand("build", "run the whole pipeline: surface, solid, grid meshes, print mesh, manifest");
  addInputOptions(*sub, a->input);
  sub->add_option("-o,--output", a->output,
                  "output folder: new, empty or an earlier build's (all or nothing; never one holding an input; default ./out)");
  sub->add_flag("--force", a->force, "write into a non-empty folder that is no earlier build (its other files are kept)");
  sub->add_option("--jobs", a->jobs, "worker threads (default: every core the machine has)")->check(CLI::PositiveNumber);
  sub->add_flag("--strict", a->strict, "a tolerance not met is an error (otherwise a warning with its figures)");
  sub->add_flag("--quiet", a->quiet, "print nothing on success but the warnings (and no progress on the terminal)");
  sub->add_flag("--verbose", a->verbose, "every stage as it starts and ends, with its time, on stderr");
  sub->callback([a] { runBuild(*a); });
}

}  // namespace bodymodel::app
