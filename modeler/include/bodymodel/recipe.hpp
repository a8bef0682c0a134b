#pragma once
// A recipe: everything a build of one specimen needs, as read from a TOML file
// (docs/recipe.md lists every key with its default). Command-line options override it.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bodymodel/curve.hpp"
#include "bodymodel/curve_model.hpp"
#include "bodymodel/sweep.hpp"

namespace bodymodel {

struct GridSize {
  int stations = 0;  // L: bands from snout to tail
  int around = 0;    // A: faces around each band
};

struct Recipe {
  std::filesystem::path file;            // the recipe itself; empty when built from options
  std::string specimen;                  // free text, named in outputs
  std::vector<std::filesystem::path> inputs;  // digitizer files, relative paths resolved against the recipe's folder
  std::string units = "mm";              // of the digitizer files: mm | cm | in
  std::optional<Eigen::Vector3d> up;     // digitizer axis pointing dorsal; empty = "auto"
  SnoutEnd snout = SnoutEnd::Auto;
  std::map<std::string, CurveRole> roles;  // curve name -> role
  std::optional<std::filesystem::path> photoLateral, photoDorsal;
  double gridMm = 10.0;                  // spacing of the photo's grid lines

  // tolerances
  double digitizerMm = 0.2;              // digitizer accuracy: fairing target
  double railContactMm = 1.0;            // sections must meet both rails this closely
  double surfaceMm = 0.05;               // sweep: the surface interpolates curves within this
  double printMm = 0.0042;               // print mesh chord tolerance (one SLA-50 layer)

  // sweep
  bool maintainHeight = false;           // Sweep2 "maintain height": scale sections by rail spacing in height only

  // outputs
  GridSize low{15, 6};
  GridSize high{70, 22};
  std::optional<std::size_t> printTriangles;  // a triangle budget instead of printMm
  std::vector<std::string> formats = {"obj", "ply", "off", "stl", "3mf", "gltf", "step", "iges"};
};

// Curve-model and sweep options that a recipe sets.
CurveModelOptions curveModelOptions(const Recipe& recipe);
SweepOptions sweepOptions(const Recipe& recipe);

}  // namespace bodymodel
