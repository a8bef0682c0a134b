#include "bodymodel/exporters/output_folder.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>

#include <set>
#include <string>
#include <system_error>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace fs = std::filesystem;

namespace {

fs::path siblingName(const fs::path& destination, const char* tag) {
  fs::path absolute = fs::absolute(destination).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  return absolute.parent_path() / ("." + absolute.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
}

// The path as the file system resolves it, for comparing places (links followed where they exist).
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

// True when `inner` is `outer` or lies below it.
bool within(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = inner.lexically_relative(outer);
  return !rel.empty() && *rel.begin() != "..";
}

[[noreturn]] void refuse(const fs::path& destination, const std::string& why) {
  throwInputError({destination.string(), 0, 0}, why);
}

bool emptyFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_empty(p, ec) && !ec;
}

// Staging folders of runs that were killed (".NAME.partial-PID" whose process is gone), and the
// ".NAME.old-PID" folders an earlier version left, are removed before a new run stages its files.
void removeLeftovers(const fs::path& destination) {
  fs::path absolute = fs::absolute(destination).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  const std::string name = absolute.filename().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(absolute.parent_path(), ec)) {
    const std::string other = entry.path().filename().string();
    for (const std::string tag : {"." + name + ".partial-", "." + name + ".old-"}) {
      if (other.rfind(tag, 0) != 0 || other.size() == tag.size()) continue;
      const std::string digits = other.substr(tag.size());
      long pid = 0;  // a name that is no process id (too long, not digits) is not a staging folder of ours
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
      if (ec != std::errc() || end != digits.data() + digits.size() || pid <= 0) continue;
      const auto owner = static_cast<pid_t>(pid);
      if (owner == ::getpid() || (::kill(owner, 0) == 0 || errno == EPERM)) continue;  // still running
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

}  // namespace

OutputFolder::OutputFolder(fs::path destination, OutputFolderOptions options) : destination_(std::move(destination)) {
  if (destination_.empty()) refuse(destination_, "no output folder given; expected -o DIR");
  std::error_code ec;
  const auto status = fs::status(destination_, ec);
  const bool exists = fs::exists(status);
  if (exists && !fs::is_directory(status))
    refuse(destination_, "is a file, not a folder; expected a new or empty folder for the outputs (-o DIR)");
  const fs::path where = resolved(destination_);
  if (within(resolved(fs::current_path()), where))
    refuse(destination_, "is the current folder or holds it; expected a folder of its own for the outputs, like -o out");
  for (const fs::path& input : options.inputs)
    if (within(resolved(input), where))
      refuse(destination_, fmt::format("holds the input {}; choose another output folder (bodymodel never replaces an input)",
                                       input.string()));
  if (exists && !emptyFolder(destination_)) {
    std::optional<std::vector<std::string>> earlier;
    if (options.earlierOutput) earlier = options.earlierOutput(destination_);
    if (!earlier && !options.force)
      refuse(destination_, "is not empty and is no earlier bodymodel output; choose a new or empty folder, or give --force "
                           "to write into it (files bodymodel does not write are kept)");
    if (earlier) earlierFiles_ = *earlier;
    replaceWhole_ = false;
  }
  removeLeftovers(destination_);
  staging_ = siblingName(destination_, "partial");
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throwIoError(staging_.string(), "cannot create the staging folder: " + ec.message());
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit(const std::string& last) {
  std::error_code ec;
  if (replaceWhole_) {
    if (fs::exists(destination_)) fs::remove(destination_, ec);  // an empty folder: nothing of the user's in it
    fs::rename(staging_, destination_, ec);
    if (ec) throwIoError(destination_.string(), "cannot move the outputs into place: " + ec.message());
  } else {
    moveFilesIn(last);
  }
  committed_ = true;
}

void OutputFolder::moveFilesIn(const std::string& last) {
  std::error_code ec;
  std::set<std::string> staged;
  for (const auto& entry : fs::directory_iterator(staging_)) staged.insert(entry.path().filename().string());
  // The earlier output's own files that this run does not write again.
  for (const std::string& old : earlierFiles_) {
    const fs::path file = destination_ / old;
    if (!staged.count(old) && file.parent_path() == destination_ && fs::is_regular_file(file)) fs::remove(file, ec);
  }
  const auto moveIn = [&](const std::string& name) {
    fs::rename(staging_ / name, destination_ / name, ec);
    if (ec) throwIoError((destination_ / name).string(), "cannot move the output into place: " + ec.message());
  };
  for (const std::string& name : staged)
    if (name != last) moveIn(name);
  if (staged.count(last)) moveIn(last);
  fs::remove_all(staging_, ec);
}

}  // namespace bodymodel
