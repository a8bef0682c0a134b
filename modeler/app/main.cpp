// The `bodymodel` command-line program: parses the command line and hands each
// subcommand to its run function. Errors become "error: FILE:LINE: ..." and exit 2 (1 for
// internal errors).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "bodymodel/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bodymodel: digitizer sessions of animal casts to body models"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
  } catch (const bodymodel::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.kind() == bodymodel::ErrorKind::Internal ? 1 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: internal: %s\n", e.what());
    return 1;
  }
  return 0;
}
