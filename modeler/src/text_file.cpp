// writeTextFile and writeFileWith (see text_file.hpp).
#include "bodymodel/text_file.hpp"

#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace {

bool writeError(int error) { return error == ENOSPC || error == EDQUOT || error == EIO || error == EFBIG || error == EROFS; }

// The operating system's reason for the last failure ("No space left on device"), when it gave one.
std::string because(const std::filesystem::path& path) {
  return errno != 0 ? std::string(": ") + std::strerror(errno) : writeFailureReason(path);
}

}  // namespace

std::string writeFailureReason(const std::filesystem::path& file) {
  if (writeError(errno)) return std::string(": ") + std::strerror(errno);
  struct statvfs disk {};
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (::statvfs(folder.c_str(), &disk) == 0 && disk.f_bavail == 0) return std::string(": ") + std::strerror(ENOSPC);
  return {};
}

void writeFileWith(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throwIoError(path.string(), "cannot open the file for writing" + because(path));
  try {
    write(out);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io && e.where().empty()) throwIoError(path.string(), e.message() + writeFailureReason(path));
    throw;
  }
  errno = 0;
  out.flush();
  if (!out) throwIoError(path.string(), "writing the file failed" + because(path));
  out.close();
  if (out.fail()) throwIoError(path.string(), "closing the file failed" + because(path));
}

void writeTextFile(const std::filesystem::path& path, std::string_view contents) {
  writeFileWith(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

}  // namespace bodymodel
