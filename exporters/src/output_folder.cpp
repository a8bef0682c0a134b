#include "bodymodel/exporters/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace fs = std::filesystem;

namespace {

// The folder a destination names: absolute, without a trailing separator, a link followed.
fs::path folderItself(const fs::path& destination) {
  fs::path absolute = fs::absolute(destination).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  std::error_code ec;
  if (fs::is_symlink(absolute, ec)) {
    const fs::path real = fs::canonical(absolute, ec);
    if (!ec) return real;
  }
  return absolute;
}

fs::path siblingName(const fs::path& folder, const char* tag) {
  return folder.parent_path() / ("." + folder.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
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

std::string osReason(int error) { return std::strerror(error); }

// The process id that ends a leftover's name ("…-PID"), or 0 when the rest is no process id.
pid_t ownerOf(const std::string& rest) {
  long pid = 0;  // a name that is no process id (too long, not digits) is not a staging folder of ours
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  if (ec != std::errc() || end != rest.data() + rest.size() || pid <= 0) return 0;
  return static_cast<pid_t>(pid);
}

bool running(pid_t pid) { return pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM; }

// Leftovers of runs that were killed, beside `folder`: a ".NAME.old-PID" is a complete old set
// that a two-rename commit had moved aside; when `folder` is missing it goes back into place.
// Every other ".NAME.partial-PID" (a staging folder, or an old set exchanged out) and
// ".NAME.old-PID" is removed. Folders of runs still going are left alone.
void repairLeftovers(const fs::path& folder) {
  const std::string name = folder.filename().string();
  std::error_code ec;
  std::vector<fs::path> partial, old;
  for (const auto& entry : fs::directory_iterator(folder.parent_path(), ec)) {
    const std::string other = entry.path().filename().string();
    for (const std::string& tag : {"." + name + ".partial-", "." + name + ".old-"}) {
      if (other.rfind(tag, 0) != 0 || other.size() == tag.size()) continue;
      const pid_t owner = ownerOf(other.substr(tag.size()));
      if (owner == 0 || running(owner)) continue;
      (tag.find(".old-") != std::string::npos ? old : partial).push_back(entry.path());
    }
  }
  for (const fs::path& aside : old) {
    std::error_code ignored;
    if (!fs::exists(folder, ignored) && (fs::rename(aside, folder, ignored), !ignored)) continue;  // put back
    fs::remove_all(aside, ignored);
  }
  for (const fs::path& staging : partial) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
  }
}

// fsync of a file or folder; the OS's reason when it fails.
std::optional<std::string> syncPath(const fs::path& p, bool folder) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
  if (fd < 0) return osReason(errno);
  const int result = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0) return osReason(error);
  return std::nullopt;
}

// The same tree at `to` made of hard links to the files at `from` (folders made anew, with the
// same permissions). Returns the errno of the first link that failed, 0 when all were made.
int linkTree(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(from, ec))) {
    fs::create_directory(to, from, ec);
    if (ec) return ec.value();
    for (const auto& entry : fs::directory_iterator(from, ec))
      if (const int error = linkTree(entry.path(), to / entry.path().filename())) return error;
    return ec ? ec.value() : 0;
  }
  return ::link(from.c_str(), to.c_str()) == 0 ? 0 : errno;  // a symlink is linked as itself
}

// Runs `job` on every item, each on a thread of its own, and returns when all are done. For
// jobs that wait for the disk rather than use the CPU (fsync, unlink on a file system that
// discards freed blocks at once): waiting together, they share the device's flushes, where
// one after the other each waits for its own (23 files: about 5 ms, against 50-150 ms).
// Where no thread can be started, this one does the job.
template <class Item, class Job>
void eachOnItsOwnThread(std::vector<Item>& items, const Job& job) {
  std::vector<std::thread> waiting;
  for (std::size_t i = 1; i < items.size(); ++i) {
    try {
      waiting.emplace_back([&job, &item = items[i]] { job(item); });
    } catch (const std::system_error&) {
      job(items[i]);
    }
  }
  if (!items.empty()) job(items.front());
  for (auto& thread : waiting) thread.join();
}

// Removes a folder and all it holds, its entries side by side (eachOnItsOwnThread). Errors
// are ignored: what is left is a leftover the next run removes.
void removeFolder(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(folder, ec)) entries.push_back(entry.path());
  eachOnItsOwnThread(entries, [](const fs::path& p) {
    std::error_code ignored;
    fs::remove_all(p, ignored);
  });
  fs::remove_all(folder, ec);
}

// Errors that say the disk cannot take the commit at all (rather than that it has no hard links).
bool outOfRoom(int error) { return error == ENOSPC || error == EDQUOT || error == EIO || error == EROFS; }

}  // namespace

OutputFolder::OutputFolder(fs::path destination, OutputFolderOptions options)
    : destination_(std::move(destination)), options_(std::move(options)) {
  if (destination_.empty()) refuse(destination_, "no output folder given; expected -o DIR");
  target_ = folderItself(destination_);
  repairLeftovers(target_);
  std::error_code ec;
  const auto status = fs::status(destination_, ec);
  existed_ = fs::exists(status);
  if (existed_ && !fs::is_directory(status))
    refuse(destination_, "is a file, not a folder; expected a new or empty folder for the outputs (-o DIR)");
  const fs::path where = resolved(destination_);
  if (within(resolved(fs::current_path()), where))
    refuse(destination_, "is the current folder or holds it; expected a folder of its own for the outputs, like -o out");
  for (const fs::path& input : options_.inputs)
    if (within(resolved(input), where))
      refuse(destination_, fmt::format("holds the input {}; choose another output folder (bodymodel never replaces an input)",
                                       input.string()));
  if (existed_ && !emptyFolder(destination_)) {
    std::optional<std::vector<std::string>> earlier;
    if (options_.earlierOutput) earlier = options_.earlierOutput(destination_);
    if (!earlier && !options_.force)
      refuse(destination_, "is not empty and is no earlier bodymodel output; choose a new or empty folder, or give --force "
                           "to write into it (files bodymodel does not write are kept)");
    if (earlier) earlierFiles_ = *earlier;
  }
  staging_ = siblingName(target_, "partial");
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec)
    throwIoError(destination_.string(), fmt::format("cannot create the staging folder {} beside it: {}",
                                                    staging_.filename().string(), ec.message()));
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::step(std::string_view name) const {
  if (options_.onCommitStep) options_.onCommitStep(name);
}

void OutputFolder::commit(const std::string& last) {
  step("staged");
  syncStagedFiles();
  std::error_code ec;
  const bool destinationThere = fs::is_directory(target_, ec);
  if (destinationThere && !carryOverUnwrittenFiles()) {
    moveFilesIn(last);
    committed_ = true;
    return;
  }
  step("linked");
  if (const auto why = syncPath(staging_, true))
    throwIoError(destination_.string(), "cannot write the staging folder to disk: " + *why);
  step("synced");
  fs::path oldSet;
  if (destinationThere) {
    oldSet = swapIn();
  } else {
    fs::rename(staging_, target_, ec);
    if (ec) throwIoError(destination_.string(), "cannot move the outputs into place: " + ec.message());
    step("exchanged");
  }
  committed_ = true;
  syncPath(target_.parent_path(), true);  // the new name on disk; the set is in place either way
  if (!oldSet.empty()) removeFolder(oldSet);  // what is left, the next run removes
  step("removed");
}

// Every staged file reaches the disk before any name changes: writeback of all of them starts
// first, then each is fsynced on a thread of its own (eachOnItsOwnThread). Every file is on
// the disk when its fsync returns, and all have returned before the commit goes on.
void OutputFolder::syncStagedFiles() const {
  struct Staged {
    fs::path file;
    int fd = -1;
    int error = 0;  // of open(), then of fsync()
  };
  std::vector<Staged> files;
  for (const auto& entry : fs::directory_iterator(staging_)) {
    if (!entry.is_regular_file()) continue;
    const int fd = ::open(entry.path().c_str(), O_RDONLY | O_CLOEXEC);
    files.push_back({entry.path(), fd, fd < 0 ? errno : 0});
    if (fd >= 0) ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  }
  eachOnItsOwnThread(files, [](Staged& s) {
    if (s.fd < 0) return;
    if (::fsync(s.fd) != 0) s.error = errno;
    ::close(s.fd);
  });
  for (const Staged& s : files)
    if (s.error != 0)
      throwIoError((destination_ / s.file.filename()).string(), "cannot write the file to disk: " + osReason(s.error));
}

// Hard links in the staging folder to what the destination holds that this run does not write
// and that no earlier run of ours wrote: the user's files survive the exchange. False when the
// file system refuses hard links (the file-by-file route is then taken).
bool OutputFolder::carryOverUnwrittenFiles() {
  std::set<std::string> skip(earlierFiles_.begin(), earlierFiles_.end());
  for (const auto& entry : fs::directory_iterator(staging_)) skip.insert(entry.path().filename().string());
  std::vector<fs::path> carried;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(target_, ec)) {
    const fs::path name = entry.path().filename();
    if (skip.count(name.string())) continue;
    const int error = linkTree(entry.path(), staging_ / name);
    carried.push_back(staging_ / name);
    if (error == 0) continue;
    if (outOfRoom(error))
      throwIoError(destination_.string(), fmt::format("cannot keep {} in the new output: {}", name.string(), osReason(error)));
    for (const fs::path& p : carried) fs::remove_all(p, ec);
    return false;
  }
  if (ec) throwIoError(destination_.string(), "cannot list the folder: " + ec.message());
  // The folder keeps its permissions (and, where allowed, its owner).
  struct stat old {};
  if (::stat(target_.c_str(), &old) == 0) {
    ::chmod(staging_.c_str(), old.st_mode & 07777);
    [[maybe_unused]] const int owner = ::chown(staging_.c_str(), old.st_uid, old.st_gid);
  }
  return true;
}

// The staging folder takes the destination's name in one exchange, or, where the file system
// has none, in two renames with the old set aside in between. Returns where the old set is.
fs::path OutputFolder::swapIn() {
  if (options_.exchange) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      step("exchanged");
      return staging_;
    }
    if (errno != EINVAL && errno != ENOSYS)
      throwIoError(destination_.string(), "cannot exchange the outputs into place: " + osReason(errno));
  }
  const fs::path aside = siblingName(target_, "old");
  std::error_code ec;
  fs::rename(target_, aside, ec);
  if (ec) throwIoError(destination_.string(), "cannot move the old output aside: " + ec.message());
  step("moved aside");
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(aside, target_, ignored);
    throwIoError(destination_.string(), "cannot move the outputs into place: " + ec.message());
  }
  step("moved in");
  return aside;
}

void OutputFolder::moveFilesIn(const std::string& last) {
  std::error_code ec;
  std::set<std::string> staged;
  for (const auto& entry : fs::directory_iterator(staging_)) staged.insert(entry.path().filename().string());
  // The earlier output's own files that this run does not write again.
  for (const std::string& old : earlierFiles_) {
    const fs::path file = target_ / old;
    if (!staged.count(old) && file.parent_path() == target_ && fs::is_regular_file(file)) fs::remove(file, ec);
  }
  const auto moveIn = [&](const std::string& name) {
    fs::rename(staging_ / name, target_ / name, ec);
    if (ec) throwIoError((destination_ / name).string(), "cannot move the output into place: " + ec.message());
  };
  for (const std::string& name : staged)
    if (name != last) moveIn(name);
  if (staged.count(last)) moveIn(last);
  fs::remove_all(staging_, ec);
}

}  // namespace bodymodel
