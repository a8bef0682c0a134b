// The `bodymodel` command-line program. Errors become "error: FILE:LINE: what is wrong"
// on stderr with exit status 2 (bad input or usage) or 1 (internal).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/opencascade_messages.hpp"
#include "bodymodel/version.hpp"
#include "commands.hpp"

namespace {
// The program runs once and exits, and a build allocates and frees photo-sized buffers (tens of
// megabytes) on several threads. glibc's defaults hand each of them back to the kernel and
// fault it in again, 4 kB at a time, the next time: a third of a build's time on a virtual
// machine. Instead keep one heap for every thread, take large buffers from it, never trim it,
// and let the kernel back it with 2 MB pages (where transparent huge pages are offered on
// request, as Debian does). The library leaves this to its host program.
void keepFreedMemoryForReuse() {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  constexpr std::size_t kBlock = 30 * kMiB, kBlocks = 8;  // the heap's first 240 MB
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 * kMiB);  // glibc's largest: buffers below 32 MB come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Grow the heap once (untouched memory costs nothing), ask for huge pages over it, give it back.
  std::array<void*, kBlocks> blocks{};
  for (auto& b : blocks) b = std::malloc(kBlock);
  const auto lo = reinterpret_cast<std::uintptr_t>(blocks.front()), hi = reinterpret_cast<std::uintptr_t>(blocks.back()) + kBlock;
  const std::uintptr_t page = 2 * kMiB, start = (lo + page - 1) & ~(page - 1), end = hi & ~(page - 1);
  if (std::all_of(blocks.begin(), blocks.end(), [](void* b) { return b != nullptr; }) && end > start)
    madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);  // a hint: refused, nothing changes
  for (void* b : blocks) std::free(b);
}
}  // namespace

int main(int argc, char** argv) {
  keepFreedMemoryForReuse();
  // OpenCASCADE's translators print transfer statistics to stdout; our output is our own.
  bodymodel::silenceOpenCascadeMessages();
  CLI::App app{"bodymodel: digitizer sessions of animal casts to body models"};
  app.set_version_flag("--version", std::string("bodymodel ") + bodymodel::versionString());
  app.require_subcommand(1);
  bodymodel::app::addCheckCommand(app);
  bodymodel::app::addSimulateCommand(app);
  bodymodel::app::addBuildCommand(app);
  bodymodel::app::addInspectCommand(app);
  bodymodel::app::addPoseCommand(app);
  bodymodel::app::addReportCommand(app);
  bodymodel::app::addHelpCommand(app);
  // Usage errors look like every other error: "error: ..." on stderr, exit status 2.
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return "error: " + std::string(e.what()) + "\n(run 'bodymodel " +
           (failed && failed->get_parent() ? failed->get_name() + " " : std::string()) + "--help' for the options)\n";
  });
  try {
    app.parse(argc, argv);  // subcommand callbacks run inside parse()
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const bodymodel::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.kind() == bodymodel::ErrorKind::Internal ? 1 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: internal: %s\n", e.what());
    return 1;
  }
  return 0;
}
