#pragma once
// The pipeline from a digitized session to a body model, as one library call:
//
//   curves      clean, classify, find the body frame, fair, place sections on the rails
//   correction  against the lateral reference photo (BuildOptions::correctCurves), on the curves
//   dorsal correction  against the top photo (BuildOptions::correctCurvesDorsal), after it
//   sweep       the two-rail sweep into one B-spline surface, and its fit to every point
//   solid       the closed B-rep solid (STEP/IGES, volume)          ┐
//   grid meshes the low and high tracking meshes, validated          ├ run concurrently
//   print mesh  the watertight mesh under the chord tolerance, validated ┘
//
// Reading the files of a recipe is the importers' job; bodymodel::build(recipe) in
// bodymodel/pipeline.hpp does both. Writing the outputs is the exporters' job
// (bodymodel/exporters/outputs.hpp). Every stage's result and diagnostics stay in the
// returned BodyModel, so a tracker or a notebook takes what it needs from it.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/body_solid.hpp"
#include "bodymodel/curve.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/mesh.hpp"
#include "bodymodel/mesh_validation.hpp"
#include "bodymodel/parallel.hpp"
#include "bodymodel/photo_correction.hpp"
#include "bodymodel/print_mesh.hpp"
#include "bodymodel/recipe.hpp"
#include "bodymodel/sweep.hpp"
#include "bodymodel/width_correction.hpp"

namespace bodymodel {

// How far a build goes.
enum class BuildStage {
  Curves,  // the curve model only
  Sweep,   // curves and surface, with the fit of every digitized point (what `check` shows)
  All,     // every stage: solid, grid meshes, print mesh and their validations
};

struct BuildOptions {
  int threads = 0;                      // worker threads; 0 = what the hardware has
  BuildStage stopAfter = BuildStage::All;
  bool requireValidPrintMesh = true;    // a print mesh that is not closed, outward and free of
                                        // self-intersections is an error (it would not print)
  bool strict = false;                  // a tolerance not met (surface to the curves, print mesh
                                        // chord) is an error; otherwise a warning with its figures
  // The correction against the lateral photo, run between the curves and the sweep (stage
  // "correction"): measures the faired curves against the photo and may add warnings. The
  // modeler reads no photo; bodymodel::build (pipeline.hpp) sets this when the recipe names a
  // lateral photo. Its result is applied to the curves unless recipe.photos.correct is false.
  std::function<PhotoCorrection(const CurveSet&, Warnings&)> correctCurves;
  // The correction against the top photo (the lateral bend and the width), run after the lateral
  // one on the curves it corrected (stage "dorsal correction"); bodymodel::build sets it when the
  // recipe names a dorsal photo. Applied unless recipe.photos.correct is false.
  std::function<DorsalPhotoCorrection(const CurveSet&, Warnings&)> correctCurvesDorsal;
};

// Told about each stage as it starts and ends (for progress on a terminal). Calls may come
// from more than one thread at a time for stages that run concurrently.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void stageStarted(std::string_view stage) = 0;
  virtual void stageFinished(std::string_view stage, double milliseconds) = 0;
  // How far a running stage has come, 0 to 1, from stages that can tell (a pose sequence's
  // fields); the others only start and finish.
  virtual void stageProgress(std::string_view stage, double fraction) {
    (void)stage;
    (void)fraction;
  }
};

struct StageTiming {
  std::string stage;  // "read", "curves", "sweep", "solid", "low mesh", ...
  double milliseconds = 0.0;
};

// A grid mesh with its grid and its validation.
struct GridMeshResult {
  GridMeshOptions grid;
  Mesh mesh;
  MeshValidation validation;
};

struct PrintMeshResult {
  PrintMesh mesh;
  MeshValidation validation;
};

struct BodyModel {
  Recipe recipe;                 // as validated; its options made the model
  DigitizedSession session;      // the points as read, in mm, digitizer frame
  CurveSet curves;               // faired rails and sections, body frame (corrected against the photo)
  std::optional<PhotoCorrection> correction;  // the correction against the lateral photo, when there was one
  std::optional<DorsalPhotoCorrection> dorsalCorrection;  // ... against the top photo, when there was one
  BodySurface surface;           // the NURBS surface and its fit to the curves and points
  BodySolid solid;               // stopAfter == All only
  GridMeshResult low, high;      // stopAfter == All only
  PrintMeshResult print;         // stopAfter == All only
  Warnings warnings;             // every stage's, in stage order
  std::vector<StageTiming> timings;  // in the order the stages started

  double timing(std::string_view stage) const;  // ms; 0 when the stage did not run
};

// Runs the stages of the pipeline on a session read with recipe.input (the recipe's
// options decide everything else). The recipe is validated first. Input and geometry errors
// name the file:line they come from; nothing is written anywhere.
BodyModel buildBodyModel(DigitizedSession session, const Recipe& recipe, const BuildOptions& options = {},
                         ProgressSink* progress = nullptr);

// Why the model's print mesh cannot be printed (not closed, more than one part, degenerate
// faces, self-intersecting, not outward), and where it intersects itself (station x and the
// angle around the body); empty when it can. With requireValidPrintMesh a build throws this as
// a Geometry error; without, the caller decides (the program keeps everything in a
// `.failed` folder beside the output to look at).
std::optional<std::string> printMeshProblem(const BodyModel& model);
// The section nearest to where the print mesh intersects itself (its label line), or empty.
SourceLocation printMeshProblemSource(const BodyModel& model);

}  // namespace bodymodel
