#pragma once
// All-or-nothing output into a folder that belongs to the user. Files are written into a
// temporary sibling folder first; only when every one was written (and verified, by the
// caller) does the set take the destination's name. A failure before that leaves the
// destination as it was.
//
// The rules (checked when the folder is opened, before anything is written):
//  - the destination must be a folder or not exist: an existing file is an input error;
//  - it must not be the current folder or one that holds it (`-o .`);
//  - it must not hold an input: the input is named, and nothing is written;
//  - a non-empty folder is written into only when it is an earlier output of the same command
//    (`earlierOutput` recognises it) or with `force`.
//
// The commit is one atomic step: the staging folder, completed with hard links to every file
// of the destination that this run does not write and that is no earlier output's own file
// (the user's notes stay), is exchanged with the destination by renameat2(RENAME_EXCHANGE),
// and the old set, now at the staging name, is removed. A kill at any moment leaves the
// complete old or the complete new set at the destination's name. Where the file system
// refuses the exchange (EINVAL, ENOSYS) the old folder is renamed aside (".NAME.old-PID") and
// the staging folder renamed into place; a kill between those two renames is repaired by the
// next run, which puts the old set back before it starts. Where hard links are refused, the
// new files move in one by one (the `last` file, the manifest, last).
//
// Leftovers beside the destination of runs that were killed (".NAME.partial-PID" and
// ".NAME.old-PID" whose process is gone) are removed when the next run opens the folder.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bodymodel {

struct OutputFolderOptions {
  bool force = false;  // write into a non-empty folder that is no earlier output (its files are kept)
  std::vector<std::filesystem::path> inputs;  // files this run reads: never inside the destination
  // The files (relative paths) that an earlier run of the same command left in `folder`, read
  // from that run's own record; empty when the folder is not such an output. Unset: no folder is.
  std::function<std::optional<std::vector<std::string>>(const std::filesystem::path& folder)> earlierOutput;
  // true: commit by renameat2(RENAME_EXCHANGE) where the file system has it; false: always the
  // two-rename route (what a file system without the exchange gets; for tests).
  bool exchange = true;
  // Test seam, unset in production: called at each named step of commit() ("staged", "linked",
  // "synced", "exchanged" or "moved aside" and "moved in", "removed"), e.g. to kill the process there.
  std::function<void(std::string_view step)> onCommitStep;
};

class OutputFolder {
 public:
  // Throws an input error naming the destination (or the input) when a rule above forbids it,
  // an Io error naming the destination when the staging folder cannot be made.
  explicit OutputFolder(std::filesystem::path destination, OutputFolderOptions options = {});
  ~OutputFolder();  // removes the temporary folder unless commit() succeeded
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write now; a fresh, empty folder next to the destination.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Makes the staged files the destination's (see above); `last`, when given, is the file that
  // moves last on the file-by-file route (a manifest that describes the others). Throws an Io
  // error naming the destination when it cannot; the destination then holds its old set.
  void commit(const std::string& last = {});

 private:
  void step(std::string_view name) const;
  void syncStagedFiles() const;
  bool carryOverUnwrittenFiles();
  std::filesystem::path swapIn();
  void moveFilesIn(const std::string& last);

  std::filesystem::path destination_;
  std::filesystem::path target_;   // the folder itself (a link given as destination resolved)
  std::filesystem::path staging_;
  OutputFolderOptions options_;
  std::vector<std::string> earlierFiles_;  // of an earlier output in the destination
  bool existed_ = false;                   // the destination was a folder when opened
  bool committed_ = false;
};

}  // namespace bodymodel
