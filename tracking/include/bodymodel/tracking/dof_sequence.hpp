#pragma once
// A sequence of the tracking model's 8 degrees of freedom, one row per video field, and its
// CSV reader (docs/sequences.md).
#include <array>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace bodymodel::tracking {

// The DOF in column order: the snout position x, y, z (mm); yaw, pitch, roll (degrees); the
// lateral and dorso-ventral bends of the tail tip, lateral and dv (mm).
inline constexpr std::array<std::string_view, 8> kDofNames = {"x", "y", "z", "yaw", "pitch", "roll", "lateral", "dv"};

// NTSC video: 59.94 fields per second (60000/1001 rounded as the source workflow states it).
inline constexpr double kDefaultFieldRateHz = 59.94;

using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, 8>;

struct DofSequence {
  std::vector<double> fields;  // field number of each row, increasing (fractional for keys given as times)
  DofMatrix dof;               // one row per field, columns in kDofNames order
};

// Reads key fields from CSV: a header naming `field` (whole field numbers) or `time` (seconds,
// converted to fields at `fieldRateHz`), plus the 8 DOF by name, in any order and case. With both
// `field` and `time`, fields are used and both must increase. Delimiter ',', ';' (then ',' may
// be a decimal comma) or tab; blank lines and lines starting with '#' are skipped.
// Throws an Input error naming `sourceName` and the line for a missing, unknown or repeated
// column, a bad or non-finite number, keys not strictly increasing, or fewer than 2 keys.
DofSequence readDofSequence(std::istream& in, const std::string& sourceName,
                            double fieldRateHz = kDefaultFieldRateHz);
// The same from a file; an Io error when it cannot be read.
DofSequence readDofSequence(const std::filesystem::path& path, double fieldRateHz = kDefaultFieldRateHz);

}  // namespace bodymodel::tracking
