#pragma once
// All-or-nothing output: files are written into a temporary sibling folder that is
// renamed into place only when the whole run succeeded. A failure leaves any existing
// folder untouched and removes the temporary one.
#include <filesystem>

namespace bodymodel {

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path destination);
  ~OutputFolder();  // removes the temporary folder unless commit() succeeded
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Where to write now; a fresh, empty folder next to the destination.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Replaces the destination by the staging folder (an existing destination is kept
  // until the new one is in place).
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace bodymodel
