#pragma once
// Reads a STEP or IGES file as a B-rep and reports what `bodymodel inspect` prints of it:
// its counts, OpenCASCADE's two validity checks, closedness, volume and area. The reading
// and the checks run in a forked child process with a time limit (OpenCASCADE's readers
// crash on some damaged files), so a damaged file is one input error naming it.
#include <Eigen/Core>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bodymodel {

struct CadValidation {
  std::string format;  // "STEP" or "IGES"
  std::size_t solids = 0;
  std::size_t shells = 0;
  std::size_t closedShells = 0;  // shells in which every edge bounds two faces
  std::size_t faces = 0;
  std::size_t edges = 0;
  bool closed = false;  // at least one shell, and every shell closed
  // BRepCheck_Analyzer: the topology and geometry of every sub-shape are consistent.
  bool valid = false;
  // BRepAlgoAPI_Check: fit for Boolean operations (no self-intersection, no too small edge,
  // ...); FreeCAD's shape.check(True) runs the same check. None when it did not finish:
  // OpenCASCADE 7.6's face self-intersection test can run for many minutes on a closed
  // B-spline face; booleanNote then says why.
  std::optional<bool> booleanValid;
  std::string booleanNote;                   // e.g. "not finished within 30 s"
  std::vector<std::string> booleanFindings;  // "SelfIntersect x 1", one per kind of finding
  std::optional<double> volumeMm3;           // of the solids; none when the file holds none
  double areaMm2 = 0.0;
  Eigen::Vector3d boxMin = Eigen::Vector3d::Zero();
  Eigen::Vector3d boxMax = Eigen::Vector3d::Zero();
};

struct CadReadOptions {
  // Reading and checking a body solid takes about a second; a file still being read after
  // this long is reported as damaged or too large.
  std::chrono::milliseconds timeout = std::chrono::seconds(120);
  // The Boolean check runs in a child of its own: past this it is reported as not finished,
  // and the rest of the report stands.
  std::chrono::milliseconds booleanCheckTimeout = std::chrono::seconds(30);
};

// True for the names `inspect` reads as CAD files: .step, .stp, .igs, .iges in any case.
bool isCadFile(const std::filesystem::path& path);

// Throws bodymodel::Error: Io when the file cannot be read; Input, naming the file, when it
// is not a readable STEP or IGES file, holds no faces, or crashes or hangs the reader.
CadValidation readCadValidation(const std::filesystem::path& path, const CadReadOptions& options = {});

}  // namespace bodymodel
