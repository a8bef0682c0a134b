#pragma once
// tracking.json: the poseable tracking model as every build writes it (docs/tracking.md has
// the schema): the grid mesh in the body frame, its rings with their station x, the midline,
// the rigid anterior body, and the DOF definitions with units, signs and order.
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::tracking {

inline constexpr int kTrackingJsonVersion = 1;

// The text of tracking.json for `model`; `specimen` names the specimen.
std::string trackingJson(const TrackingModel& model, const std::string& specimen);

// Reads tracking.json from a stream. A file that is no tracking.json,
// or one whose members are missing, mistyped or disagree, is an Input error at
// sourceName:line:column of the offending text (or naming the member).
TrackingModel readTrackingJson(std::istream& in, const std::string& sourceName = "<stream>");
// From a file; an Io error when it cannot be opened.
TrackingModel readTrackingJson(const std::filesystem::path& path);

}  // namespace bodymodel::tracking
