#pragma once
// A recipe: everything one build of one specimen needs. It holds the stages' own option
// structs, so every default is written once, in its struct, with its comment.
//
// A recipe comes from a TOML file (importers/recipe_reader.hpp), from command-line options
// or Python keywords (recipe_options.hpp sets any option by name), or is filled in by a
// library user. Whatever its source, validate() checks it the same way before a build.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/print_mesh.hpp"
#include "bodymodel/sweep.hpp"

namespace bodymodel {

struct InputOptions {
  std::vector<std::filesystem::path> files;  // digitizer files (a recipe's relative paths are taken from its folder)
  std::string units = "mm";                  // length unit of the digitizer files: mm | cm | in
};

struct PhotoOptions {
  std::optional<std::filesystem::path> lateral;  // fresh animal on its side over the grid
  std::optional<std::filesystem::path> dorsal;   // fresh animal seen from above
  double gridMm = 10.0;                          // spacing of the photo's grid lines, mm
  bool correct = true;                           // correct the curves against the lateral photo; false:
                                                 // measure and report the correction, apply none
  std::optional<double> cameraHeightMm;          // the camera's height above the grid, mm; set: the outline's
                                                 // parallax is corrected (unset: none, docs/photo.md says how much)
  double liftMm = 0.0;                           // how far the fish floats above the grid, mm (with cameraHeightMm)
};

// The poseable tracking model written as tracking.json (bodymodel::tracking).
struct TrackingOptions {
  double rigidFraction = 0.4;  // rigid anterior body, a fraction of the body length (0 < f < 1);
                               // the two bends act only behind it
};

// Every file format a build can write; the one list of them.
enum class OutputFormat { Obj, Ply, Off, Stl, StlAscii, ThreeMf, Gltf, Glb, Step, Iges };

inline constexpr OutputFormat kOutputFormats[] = {OutputFormat::Obj, OutputFormat::Ply,      OutputFormat::Off,
                                                  OutputFormat::Stl, OutputFormat::StlAscii, OutputFormat::ThreeMf,
                                                  OutputFormat::Gltf, OutputFormat::Glb,     OutputFormat::Step,
                                                  OutputFormat::Iges};
using OutputFormats = std::set<OutputFormat>;

// "obj", "ply", "off", "stl", "stl-ascii", "3mf", "gltf", "glb", "step", "iges".
const char* toString(OutputFormat format);
std::optional<OutputFormat> outputFormatFromString(std::string_view name);
// Grid and print meshes are written in mesh formats; step and iges hold the solid.
bool isMeshFormat(OutputFormat format);
// Written unless the recipe says otherwise: every format but stl-ascii and glb.
OutputFormats defaultOutputFormats();

struct Recipe {
  std::filesystem::path file;  // the recipe file itself; empty when made in code or from options
  std::string specimen;        // free text named in every output; empty: "bodymodel specimen"
  InputOptions input;
  PhotoOptions photos;
  CurveModelOptions curves;    // fairing tolerance, rail contact, up axis, snout end, roles
  SweepOptions sweep;          // surface tolerance, maintain height
  GridMeshOptions low = lowGridOptions();    // the tracking grid
  GridMeshOptions high = highGridOptions();  // the electrosensory grid
  PrintMeshOptions print;      // chord tolerance or triangle budget of the print mesh
  TrackingOptions tracking;    // the poseable model's rigid anterior body
  OutputFormats formats = defaultOutputFormats();

  // Where each option was set ("tolerances.print_mm" -> recipe.toml:12:1, or "command
  // line"), so that validate() names the place a bad value came from.
  std::map<std::string, SourceLocation> origins;

  std::string specimenName() const { return specimen.empty() ? "bodymodel specimen" : specimen; }
};

// Checks every value of the recipe against the limits of the stage that uses it, and that it
// names at least one digitizer file. Throws an input error at the option's origin that names
// the option, the value found and what was expected.
void validate(const Recipe& recipe);

}  // namespace bodymodel
