// `bodymodel inspect` (not written yet: the subcommand exists so the program links).
#include "bodymodel/error.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addInspectCommand(CLI::App& app) {
  auto* sub = app.add_subcommand("inspect", "(not available yet)");
  sub->callback([] { throw Error(ErrorKind::Input, "'inspect' is not available in this build yet"); });
}

}  // namespace bodymodel::app
