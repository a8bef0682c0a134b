#pragma once
// What every reader asks of a file before it reads it: that it exists, is a regular file (not
// a folder, a FIFO or a device such as /dev/zero, which would be read until memory runs out),
// can be opened, and is not larger than a limit.
#include <cstdint>
#include <filesystem>

namespace bodymodel {

// Digitizer sessions and recipes are text of at most a few megabytes; a cast traced densely
// for an hour stays far below this.
inline constexpr std::uintmax_t kMaxInputBytes = 256ull << 20;  // 256 MiB
// Meshes given to `inspect`: an ASCII STL of a few million triangles.
inline constexpr std::uintmax_t kMaxMeshBytes = 4ull << 30;  // 4 GiB

// Throws an Io error naming the path and saying what was expected when it is missing, not a
// regular file, unreadable, or larger than `maxBytes`.
void requireInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes = kMaxInputBytes);

}  // namespace bodymodel
