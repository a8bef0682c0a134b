#include "bodymodel/importers/input_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "bodymodel/error.hpp"

namespace bodymodel {

void requireInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throwIoError(path.string(), "cannot read: no such file");
  if (fs::is_directory(status)) throwIoError(path.string(), "cannot read: is a directory, expected a file");
  if (!fs::is_regular_file(status))
    throwIoError(path.string(), "cannot read: not a regular file (a device, FIFO or socket); expected a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > maxBytes)
    throwIoError(path.string(), fmt::format("cannot read: {} bytes, more than the {} MiB an input may have", size, maxBytes >> 20));
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throwIoError(path.string(), "cannot read: permission denied or unreadable");
}

}  // namespace bodymodel
