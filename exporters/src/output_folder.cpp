#include "bodymodel/exporters/output_folder.hpp"

#include <unistd.h>

#include <string>
#include <system_error>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace fs = std::filesystem;

namespace {
fs::path siblingName(const fs::path& destination, const char* tag) {
  fs::path absolute = fs::absolute(destination).lexically_normal();
  if (absolute.filename().empty()) absolute = absolute.parent_path();
  return absolute.parent_path() /
         ("." + absolute.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
}
}  // namespace

OutputFolder::OutputFolder(fs::path destination) : destination_(std::move(destination)) {
  staging_ = siblingName(destination_, "partial");
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throwIoError(staging_.string(), "cannot create output folder: " + ec.message());
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  std::error_code ec;
  const fs::path old = siblingName(destination_, "old");
  const bool hadDestination = fs::exists(destination_);
  if (hadDestination) {
    fs::remove_all(old, ec);
    fs::rename(destination_, old, ec);
    if (ec) throwIoError(destination_.string(), "cannot move the old output aside: " + ec.message());
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    if (hadDestination) fs::rename(old, destination_, ec);
    throwIoError(destination_.string(), "cannot move the new output into place: " + ec.message());
  }
  committed_ = true;
  if (hadDestination) fs::remove_all(old, ec);
}

}  // namespace bodymodel
