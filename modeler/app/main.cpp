// The `bodymodel` command-line program. Errors become "error: FILE:LINE: what is wrong"
// on stderr with exit status 2 (bad input or usage) or 1 (internal).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <malloc.h>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/opencascade_messages.hpp"
#include "bodymodel/version.hpp"
#include "commands.hpp"

namespace {
// The program runs once and exits, and a build allocates and frees photo-sized buffers (tens of
// megabytes) over and over on several threads. glibc's defaults hand each of them back to the
// kernel and fault it in again, page by page, the next time (a third of a build's time on a
// virtual machine). Keep freed memory for reuse instead: one heap for every thread, large
// buffers taken from it, nothing trimmed. The library leaves this to its host program.
void keepFreedMemoryForReuse() {
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: buffers below 32 MB come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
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
