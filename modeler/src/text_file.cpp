#include "bodymodel/text_file.hpp"

#include <fstream>

#include "bodymodel/error.hpp"

namespace bodymodel {

void writeTextFile(const std::filesystem::path& path, std::string_view contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throwIoError(path.string(), "cannot open the file for writing");
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.flush();
  if (!out) throwIoError(path.string(), "cannot write the file");
}

}  // namespace bodymodel
