#pragma once
// Writing a whole text file and checking that it was written.
#include <filesystem>
#include <string_view>

namespace bodymodel {

// Writes `contents` to `path` (replacing it), bytes as given. Throws an Io error naming the
// path when the file cannot be opened or written.
void writeTextFile(const std::filesystem::path& path, std::string_view contents);

}  // namespace bodymodel
