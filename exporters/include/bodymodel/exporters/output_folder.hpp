#pragma once
// All-or-nothing output into a folder that belongs to the user. Files are written into a
// temporary sibling folder first; only when every one was written do they move into the
// destination. A failure before that leaves the destination as it was.
//
// The rules (checked when the folder is opened, before anything is written):
//  - the destination must be a folder or not exist: an existing file is an input error;
//  - it must not be the current folder or one that holds it (`-o .`);
//  - it must not hold an input: the input is named, and nothing is written;
//  - a non-empty folder is written into only when it is an earlier output of the same command
//    (`earlierOutput` recognises it) or with `force`.
// Nothing bodymodel did not write is ever deleted: an empty or new destination is replaced by
// the staging folder in one rename; otherwise the new files move in one by one, and of the
// earlier output's own files those not written again are removed.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bodymodel {

struct OutputFolderOptions {
  bool force = false;  // write into a non-empty folder that is no earlier output (its files are kept)
  std::vector<std::filesystem::path> inputs;  // files this run reads: never inside the destination
  // The files (relative paths) that an earlier run of the same command left in `folder`, read
  // from that run's own record; empty when the folder is not such an output. Unset: no folder is.
  std::function<std::optional<std::vector<std::string>>(const std::filesystem::path& folder)> earlierOutput;
};

class OutputFolder {
 public:
  // Throws an input error naming the destination (or the input) when a rule above forbids it,
  // an Io error when the staging folder cannot be made.
  explicit OutputFolder(std::filesystem::path destination, OutputFolderOptions options = {});
  ~OutputFolder();  // removes the temporary folder unless commit() succeeded
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write now; a fresh, empty folder next to the destination.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Moves the staged files into the destination (see the rules above); `last`, when given, is
  // moved after every other file (a manifest that describes them).
  void commit(const std::string& last = {});

 private:
  void moveFilesIn(const std::string& last);

  std::filesystem::path destination_;
  std::filesystem::path staging_;
  std::vector<std::string> earlierFiles_;  // of an earlier output in the destination
  bool replaceWhole_ = true;               // destination new or empty: one rename
  bool committed_ = false;
};

}  // namespace bodymodel
