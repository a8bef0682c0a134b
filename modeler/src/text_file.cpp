// writeTextFile and writeFileWith (see text_file.hpp).
#include "bodymodel/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace {

// The operating system's reason for the last failure ("No space left on device"), when it gave one.
std::string because() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace

void writeFileWith(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throwIoError(path.string(), "cannot open the file for writing" + because());
  try {
    write(out);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io && e.where().empty()) throwIoError(path.string(), e.message());
    throw;
  }
  errno = 0;
  out.flush();
  if (!out) throwIoError(path.string(), "writing the file failed" + because());
  out.close();
  if (out.fail()) throwIoError(path.string(), "closing the file failed" + because());
}

void writeTextFile(const std::filesystem::path& path, std::string_view contents) {
  writeFileWith(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

}  // namespace bodymodel
