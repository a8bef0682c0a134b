#pragma once
// What tests of output folders share: a fresh scratch path, and an output's manifest entry.
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace bodymodel::test {

// A file's bytes ("" when it cannot be read).
inline std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes `text` to p, making its folder.
inline void putFile(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// What lies beside `folder` that is not `folder` itself (staging folders, old sets).
inline std::vector<std::string> entriesBeside(const std::filesystem::path& folder) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(folder.parent_path()))
    if (e.path().filename() != folder.filename()) found.push_back(e.path().filename().string());
  return found;
}

// A test's own rule for "an earlier output": a folder holding record.txt, which lists its files.
inline std::optional<std::vector<std::string>> recordedOutput(const std::filesystem::path& folder) {
  if (!std::filesystem::exists(folder / "record.txt")) return std::nullopt;
  std::vector<std::string> files{"record.txt"};
  std::istringstream list(fileBytes(folder / "record.txt"));
  for (std::string name; list >> name;) files.push_back(name);
  return files;
}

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

// report.html without its timings table (the one part of it that the manifest's timings make
// differ from run to run); the text as it is when it has none.
inline std::string reportWithoutTimings(const std::string& html) {
  const auto start = html.find("<section id=\"timings\">");
  if (start == std::string::npos) return html;
  const auto end = html.find("</section>", start);
  return html.substr(0, start) + (end == std::string::npos ? "" : html.substr(end));
}

// Expects every file of folder `a` but manifest.json (which carries timings) to have the same
// bytes in folder `b`, report.html but for its timings table; returns how many files were compared.
inline std::size_t expectSameFilesButManifest(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto bytes = fileBytes;
  std::size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(a)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json") continue;
    if (name == "report.html")
      EXPECT_EQ(reportWithoutTimings(bytes(entry.path())), reportWithoutTimings(bytes(b / name))) << name;
    else
      EXPECT_EQ(bytes(entry.path()), bytes(b / name)) << name;
    ++compared;
  }
  return compared;
}

}  // namespace bodymodel::test
