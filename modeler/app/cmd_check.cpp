// `bodymodel check` (not written yet: the subcommand exists so the program links).
#include "bodymodel/error.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addCheckCommand(CLI::App& app) {
  auto* sub = app.add_subcommand("check", "(not available yet)");
  sub->callback([] { throw Error(ErrorKind::Input, "'check' is not available in this build yet"); });
}

}  // namespace bodymodel::app
