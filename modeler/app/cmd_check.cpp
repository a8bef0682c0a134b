// `bodymodel check INPUT...`: reads and validates the inputs, prints what was found: every
// curve's role, fairing and rail contacts, and how far every digitized point lies from the
// surface the sweep makes of them.
#include <fmt/format.h>

#include <cstdio>
#include <optional>

#include "bodymodel/pipeline.hpp"
#include "bodymodel/warning_summary.hpp"
#include "commands.hpp"
#include "inputs.hpp"
#include "terminal_progress.hpp"

namespace bodymodel::app {
namespace {

void printCurve(const FairedCurve& c, bool section) {
  const std::string dash = "-";
  fmt::print("{:<16} {:<13} {:>6} {:>9.2f} {:>9.2f} {:>8.3f} {:>8.3f} {:>9} {:>9} {:>8}\n", c.name, toString(c.role),
             c.points.size(), c.lengthMm, c.closureGapMm, c.fairRmsMm, c.fairMaxMm,
             section ? fmt::format("{:.3f}", c.dorsal.traceGapMm) : dash, section ? fmt::format("{:.3f}", c.ventral.traceGapMm) : dash,
             section ? fmt::format("{:.1f}", c.stationMm) : dash);
}

void printCurves(const BodyModel& m) {
  const CurveSet& set = m.curves;
  std::size_t points = 0;
  for (const auto& c : m.session.curves) points += c.points.size();
  if (!m.recipe.specimen.empty()) fmt::print("specimen: {}\n", m.recipe.specimen);
  fmt::print("read {} curves, {} points from {} file(s) in {}; body length {:.1f} mm\n\n", m.session.curves.size(), points,
             m.recipe.input.files.size(), m.recipe.input.units, set.bodyLengthMm);
  fmt::print("{:<16} {:<13} {:>6} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9} {:>8}\n", "curve", "role", "points", "length", "closure",
             "fair rms", "fair max", "dorsal", "ventral", "station");
  fmt::print("{:<16} {:<13} {:>6} {:>9} {:>9} {:>8} {:>8} {:>9} {:>9} {:>8}\n", "", "", "", "mm", "gap mm", "mm", "mm",
             "gap mm", "gap mm", "x mm");
  printCurve(set.dorsalRail, false);
  printCurve(set.ventralRail, false);
  for (const auto& s : set.sections) printCurve(s, true);
  double worstRms = std::max(set.dorsalRail.fairRmsMm, set.ventralRail.fairRmsMm);
  for (const auto& s : set.sections) worstRms = std::max(worstRms, s.fairRmsMm);
  fmt::print("\n2 rails, {} sections; worst fairing RMS {:.3f} mm (digitizer tolerance {:.3f} mm)\n", set.sections.size(),
             worstRms, m.recipe.curves.digitizerToleranceMm);
}

void printDeviation(const BodySurface& body) {
  fmt::print("\nsurface: {}x{} control points; digitized points to surface RMS {:.3f} mm, max {:.3f} mm ({} points)\n",
             body.controlPointsAround, body.controlPointsAlong, body.raw.rmsMm, body.raw.maxMm, body.raw.points);
  fmt::print("{:<16} {:>6} {:>8} {:>8}\n", "curve", "points", "rms mm", "max mm");
  for (const auto& c : body.raw.curves) fmt::print("{:<16} {:>6} {:>8.3f} {:>8.3f}\n", c.curve, c.points, c.rmsMm, c.maxMm);
  fmt::print("worst points:\n");
  for (std::size_t i = 0; i < std::min<std::size_t>(5, body.raw.worst.size()); ++i)
    fmt::print("  {}: {} is {:.3f} mm from the surface\n", body.raw.worst[i].source.str(), body.raw.worst[i].curve,
               body.raw.worst[i].distanceMm);
}

// The correction against the lateral photo: registration, uncertainty and the per-station table.
void printCorrection(const BodyModel& m) {
  if (!m.correction) return;
  const PhotoCorrection& c = *m.correction;
  fmt::print("\ncorrection against {}: registration scale {:.5f} (photo mm per model mm), outline RMS {:.3f} mm "
             "(mirrored {:.3f} mm); photo {:.2f} mm long\n",
             c.photo, c.registrationScale, c.registrationRmsMm, c.mirroredRmsMm, c.photoLengthMm);
  fmt::print("uncertainty: photo {:.3f} mm (grid {:.3f} mm, silhouette {:.3f} mm), with the curves {:.3f} mm at the head, "
             "tilt {:.5f} rad; {}\n",
             c.correction.photoToleranceMm, c.calibrationRmsMm, c.silhouetteAccuracyMm, c.correction.toleranceMm,
             c.correction.tiltUncertainty,
             !c.applied ? "not applied (photos.correct = false)"
                        : c.correction.any() ? fmt::format("applied, up to {:.3f} mm", c.correction.maxMoveMm)
                                             : std::string("none applied (every difference within its tolerance)"));
  fmt::print("{:<16} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>7} {:>7}\n", "section", "x", "dorsal", "ventral", "dorsal",
             "ventral", "midline", "scale", "scale", "tol", "applied");
  fmt::print("{:<16} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>7} {:>7}\n", "", "mm", "meas. mm", "meas. mm", "mm", "mm",
             "mm", "above", "below", "mm", "");
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const CorrectionStation& s = c.table[i];
    fmt::print("{:<16} {:>8.2f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>8.4f} {:>8.4f} {:>7.3f} {:>7}\n",
               m.curves.sections[i].name, s.xMm, s.measuredDorsalMm, s.measuredVentralMm, s.dorsalMm, s.ventralMm,
               s.midlineOffsetMm, s.scaleAbove, s.scaleBelow, s.toleranceMm, c.applied && s.applied ? "yes" : "no");
  }
}

// The correction against the top photo: registration, uncertainty and the per-station table.
void printDorsalCorrection(const BodyModel& m) {
  if (!m.dorsalCorrection) return;
  const DorsalPhotoCorrection& c = *m.dorsalCorrection;
  fmt::print("\ncorrection against the top photo {}: registration scale {:.5f} (photo mm per model mm), outline RMS {:.3f} mm "
             "(mirrored {:.3f} mm); photo {:.2f} mm long\n",
             c.photo, c.registrationScale, c.registrationRmsMm, c.mirroredRmsMm, c.photoLengthMm);
  fmt::print("uncertainty: photo {:.3f} mm (grid {:.3f} mm, silhouette {:.3f} mm), with the curves {:.3f} mm at the head, "
             "tilt {:.5f} rad; {}\n",
             c.correction.photoToleranceMm, c.calibrationRmsMm, c.silhouetteAccuracyMm, c.correction.toleranceMm,
             c.correction.tiltUncertainty,
             !c.applied ? "not applied (photos.correct = false)"
                        : c.correction.any() ? fmt::format("applied, up to {:.3f} mm, sections turned up to {:.2f} deg",
                                                           c.correction.maxMoveMm, c.correction.maxTiltDeg)
                                             : std::string("none applied (every difference within its tolerance)"));
  fmt::print("{:<16} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>6} {:>7} {:>7}\n", "section", "x", "right", "left", "right",
             "left", "midline", "width", "tilt", "tol", "applied");
  fmt::print("{:<16} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>6} {:>7} {:>7}\n", "", "mm", "meas. mm", "meas. mm", "mm", "mm",
             "y mm", "scale", "deg", "mm", "");
  for (std::size_t i = 0; i < c.table.size(); ++i) {
    const WidthStation& s = c.table[i];
    fmt::print("{:<16} {:>8.2f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>8.4f} {:>6.2f} {:>7.3f} {:>7}\n",
               m.curves.sections[i].name, s.xMm, s.measuredRightMm, s.measuredLeftMm, s.rightMm, s.leftMm, s.midlineOffsetMm,
               s.widthScale, s.tiltDeg, s.toleranceMm, c.applied && s.applied ? "yes" : "no");
  }
}

struct CheckArguments {
  InputArguments input;
  bool strict = false;
};

void runCheck(const CheckArguments& args) {
  BuildOptions options;
  options.stopAfter = BuildStage::Sweep;
  options.strict = args.strict;
  std::optional<TerminalProgress> terminal;
  if (progressOnTerminal(false)) terminal.emplace();
  const BodyModel m = build(resolveRecipe(args.input), options, terminal ? &*terminal : nullptr);
  terminal.reset();  // the status line is gone before the report
  printCurves(m);
  printCorrection(m);
  printDorsalCorrection(m);
  printDeviation(m.surface);
  if (!m.warnings.empty()) {
    fmt::print("\n{} warning(s):\n", m.warnings.size());
    for (const auto& line : warningReport(summariseWarnings(m.warnings))) fmt::print("  {}\n", line);
  }
  std::fflush(stdout);
}

}  // namespace

void addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  auto* sub = app.add_subcommand("check", "validate inputs only; prints what was found");
  addInputOptions(*sub, args->input);
  sub->add_flag("--strict", args->strict, "a tolerance not met is an error (otherwise a warning with its figures)");
  sub->callback([args] { runCheck(*args); });
}

}  // namespace bodymodel::app
