// `bodymodel build` (not written yet: the subcommand exists so the program links).
#include "bodymodel/error.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addBuildCommand(CLI::App& app) {
  auto* sub = app.add_subcommand("build", "(not available yet)");
  sub->callback([] { throw Error(ErrorKind::Input, "'build' is not available in this build yet"); });
}

}  // namespace bodymodel::app
