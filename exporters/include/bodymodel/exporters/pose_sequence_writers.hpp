#pragma once
// The outputs of a posed sequence (bodymodel::tracking) from a dense F × 8 DOF matrix, one
// field per row (docs/tracking.md, "Sequence outputs"):
//   dof.csv          the dense DOF: field, x, y, z, yaw, pitch, roll, lateral, dv
//   vertices.npy     every field's posed vertices, float64 (F, N, 3), the form Python trackers read
//   field-NNNNN.EXT  one posed mesh per field (OBJ, PLY or any mesh format by extension)
//   motion.gltf/.bin the sequence as morph targets with a weight animation (any glTF viewer)
#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bodymodel/tracking/pose.hpp"

namespace bodymodel {

struct PoseSequenceOptions {
  tracking::Scale scale;             // applied to every field
  double fieldRate = 59.94;          // fields per second: the glTF animation's clock (NTSC video)
  std::string meshExtension = "obj"; // per-field meshes: obj, ply, off, stl, 3mf, gltf, glb; empty: none
  bool npy = true;                   // vertices.npy
  bool gltf = true;                  // motion.gltf and motion.bin
  int gltfMaxTargets = 600;          // morph targets at most (weights grow as targets²): longer
                                     // sequences use every k-th field, k as small as that allows
  std::function<void(std::size_t written, std::size_t total)> onFieldWritten;  // after each
                                     // per-field mesh (progress on a terminal); empty: not told
};

// Field numbers `fields` (one per row of `dof`, increasing) name the rows. Writes into `dir`
// (created when missing) and returns the files written, relative to it. Throws Input errors
// for bad DOF (pose's) or mismatched sizes, Io errors naming a file that cannot be written.
std::vector<std::string> writePoseSequence(const tracking::TrackingModel& model, const std::vector<double>& fields,
                                           const Eigen::Ref<const tracking::DofMatrix>& dof, const std::filesystem::path& dir,
                                           const PoseSequenceOptions& options = {});

// An NPY (format 1.0) file of float64 values with the given shape, C order.
void writeNpy(const std::filesystem::path& path, const std::vector<std::size_t>& shape, const std::vector<double>& values);

}  // namespace bodymodel
