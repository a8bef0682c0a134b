#pragma once
// A zip archive in memory, for package formats (3MF). Entries are deflated with zlib; every
// entry carries the fixed date 1980-01-01 00:00 (the zip epoch), so the same entries give
// the same bytes on every run. Private to the exporters layer.
#include <string>
#include <string_view>

namespace bodymodel::detail {

class ZipPackage {
 public:
  // zlib's level: 1 is about four times faster than the default 6 and makes files a few
  // per cent larger; a mesh package is written far more often than it is shipped.
  // besideThreads: a large entry is checksummed on a thread of its own beside its compression.
  explicit ZipPackage(int compressionLevel = 1, bool besideThreads = true) : level_(compressionLevel), beside_(besideThreads) {}

  void add(std::string_view name, std::string_view contents);
  // The whole archive: local entries, central directory, end record.
  std::string finish();

 private:
  int level_;
  bool beside_;
  int entries_ = 0;
  std::string body_;       // local headers and data
  std::string directory_;  // central directory records
};

}  // namespace bodymodel::detail
