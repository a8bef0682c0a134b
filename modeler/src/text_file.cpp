// writeTextFile and writeFileWith (see text_file.hpp).
#include "bodymodel/text_file.hpp"

#include <fstream>

#include "bodymodel/error.hpp"

namespace bodymodel {

void writeFileWith(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throwIoError(path.string(), "cannot open the file for writing");
  try {
    write(out);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Io && e.where().empty()) throwIoError(path.string(), e.message());
    throw;
  }
  out.flush();
  if (!out) throwIoError(path.string(), "writing the file failed (disk full or no permission?)");
  out.close();
  if (out.fail()) throwIoError(path.string(), "closing the file failed");
}

void writeTextFile(const std::filesystem::path& path, std::string_view contents) {
  writeFileWith(path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

}  // namespace bodymodel
