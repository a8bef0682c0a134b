#pragma once
// SHA-256 of a file, for the input checksums of manifest.json (private to the exporters layer;
// OpenSSL's libcrypto computes it).
#include <filesystem>
#include <string>
#include <string_view>

namespace bodymodel::detail {

// Lower-case hex digest of `bytes`.
std::string sha256Hex(std::string_view bytes);
// Of the file's contents; throws an Io error naming the file when it cannot be read.
std::string fileSha256Hex(const std::filesystem::path& file);

}  // namespace bodymodel::detail
