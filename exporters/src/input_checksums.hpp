#pragma once
// The inputs of a build with their SHA-256, for manifest.json's "input_checksums" (private to
// the exporters layer): a report can then be matched to its session files.
#include <nlohmann/json.hpp>

#include "bodymodel/body_model.hpp"

namespace bodymodel::detail {

// [{path, sha256}] of every file the build read (sessions, recipe, photos); sha256 is null for
// a file that can no longer be read.
nlohmann::ordered_json inputChecksums(const BodyModel& model);

}  // namespace bodymodel::detail
