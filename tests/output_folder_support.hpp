#pragma once
// What tests of output folders share: a fresh scratch path, and an output's manifest entry.
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace bodymodel::test {

// temp/bodymodel_<suite>_<name>_<pid>, removed first.
inline std::filesystem::path scratchPath(const std::string& suite, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("bodymodel_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

// The entry of manifest["outputs"] whose path is `path`, or nullptr.
inline const nlohmann::json* manifestOutput(const nlohmann::json& manifest, const std::string& path) {
  for (const auto& o : manifest["outputs"])
    if (o["path"] == path) return &o;
  return nullptr;
}

}  // namespace bodymodel::test
