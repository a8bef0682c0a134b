#include "input_checksums.hpp"

#include <filesystem>
#include <vector>

#include "bodymodel/error.hpp"
#include "sha256.hpp"

namespace bodymodel::detail {

nlohmann::ordered_json inputChecksums(const BodyModel& m) {
  std::vector<std::filesystem::path> files = m.recipe.input.files;
  if (!m.recipe.file.empty()) files.push_back(m.recipe.file);
  for (const auto& photo : {m.recipe.photos.lateral, m.recipe.photos.dorsal})
    if (photo) files.push_back(*photo);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& f : files) {
    nlohmann::ordered_json sha = nullptr;
    try {
      sha = fileSha256Hex(f);
    } catch (const Error&) {
      // gone since it was read: recorded as unknown rather than failing the whole build
    }
    list.push_back({{"path", f.string()}, {"sha256", sha}});
  }
  return list;
}

}  // namespace bodymodel::detail
