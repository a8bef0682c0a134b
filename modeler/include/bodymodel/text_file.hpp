#pragma once
// Writing a whole file with every failure reported: the one place that opens, writes,
// flushes and closes an output file and turns any failure into an Io error naming it.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace bodymodel {

// Writes `contents` to `path` byte for byte (no newline translation, so binary contents are
// safe too), replacing the file. Throws bodymodel::Error of kind Io naming the path when it
// cannot be opened, written or closed.
void writeTextFile(const std::filesystem::path& path, std::string_view contents);

// The same for writers that stream: opens `path`, runs write(out), then flushes and closes
// it. An Io error the writer throws without a location is thrown again naming the path.
void writeFileWith(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// Why writing `file` failed as the OS says it (": No space left on device"): from errno when it
// holds a write error, else ": No space left on device" when the file system has no room left;
// "" when neither tells. For writers whose failures carry no errno (streams, OCC, assimp).
std::string writeFailureReason(const std::filesystem::path& file);

}  // namespace bodymodel
