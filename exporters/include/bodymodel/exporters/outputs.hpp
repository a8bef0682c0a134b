#pragma once
// Writes a body model's outputs into one folder, all or nothing:
//   low-LxA.* and high-LxA.*   the grid meshes, in every mesh format of the recipe
//   print.stl / print-ascii.stl / print.3mf   the print mesh
//   surface.step, surface.igs  the closed solid
//   curves.json                the faired curves, their figures and the warnings
//   points.json                every digitized point (body frame, distance to the surface), the removed ones
//   tracking.json              the poseable tracking model of the low mesh (docs/tracking.md)
//   report.html                figures, tables and a 3-D view of the others (report.hpp), made last
//   manifest.json              every output with its counts and validation, the fit, timings
//   warnings.txt               more than 30 warnings only: each one (at most 10,000 lines)
// Files go to a temporary sibling folder; each is read back and compared with what was meant
// (a mesh file with the mesh, corner by corner; manifest counts and validations come from the
// files as read back), and the set takes the destination's name in one atomic exchange only
// when all are right (OutputFolder), so a failure or a kill leaves the destination as it was.
// The folder is the user's: one that holds an input, a file, the current folder, or a
// non-empty folder that is no earlier output (no bodymodel manifest.json) is refused unless
// the rules allow it; of an earlier output only its own listed files are replaced or removed.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/body_model.hpp"

namespace bodymodel {

struct WriteOptions {
  int threads = 0;  // files written at once: N >= 1, or 0 for one per hardware thread; the
                    // files do not depend on it
  bool force = false;  // write into a non-empty folder that is no earlier bodymodel output
                       // (its other files are kept); see output_folder.hpp for every rule
  // Test seams, unset in production. afterEachWrite: called with each file in the staging
  // folder right after it was written and before it is read back (a test may throw there, or
  // damage the file). onCommitStep: see OutputFolderOptions.
  std::function<void(const std::filesystem::path& file)> afterEachWrite;
  std::function<void(std::string_view step)> onCommitStep;
};

// Writes every output of `model` (which must have run every stage) into `dir`. Returns the
// paths written, relative to `dir`, manifest.json last. Throws an Io error naming the file (at
// `dir`) that could not be written or does not read back as meant, with the OS's reason.
std::vector<std::string> writeOutputs(const BodyModel& model, const std::filesystem::path& dir, const WriteOptions& options = {});

// A model whose print mesh cannot be printed (printMeshProblem) is no output: nothing is
// written to `dir`, and everything it made is written by writeOutputs' rules to `dir`.failed
// beside it, to look at (print.stl shows the fold, manifest.json has the figures). Throws the
// Geometry error that says so (where the mesh folds, at the nearest section's line, and the
// folder kept); returns without writing anything when the print mesh is fine. `dir` the
// current folder or one above it keeps nothing (it has no name to add ".failed" to).
void refuseUnprintableModel(const BodyModel& model, const std::filesystem::path& dir, const WriteOptions& options = {});

// The text of manifest.json for `model` as writeOutputs names its files; `writeMs` is
// recorded as the "write" stage.
std::string manifestJson(const BodyModel& model, double writeMs = 0.0);

// The files an earlier build left in `folder`, from its manifest.json (every listed path, glTF
// buffers, the manifest itself); empty when the folder holds no bodymodel manifest.
std::optional<std::vector<std::string>> earlierBuildOutput(const std::filesystem::path& folder);

// The text of curves.json: body length, every curve's figures, the warnings.
std::string curvesJson(const BodyModel& model);
// corrections.csv: the correction against the lateral photo at each section's station, mm
// (empty without one).
std::string correctionsCsv(const BodyModel& model);
// corrections-dorsal.csv: the correction against the top photo at each section's station, mm
// (empty without one).
std::string dorsalCorrectionsCsv(const BodyModel& model);

}  // namespace bodymodel
