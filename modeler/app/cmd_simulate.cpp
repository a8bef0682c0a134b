// `bodymodel simulate` (not written yet: the subcommand exists so the program links).
#include "bodymodel/error.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addSimulateCommand(CLI::App& app) {
  auto* sub = app.add_subcommand("simulate", "(not available yet)");
  sub->callback([] { throw Error(ErrorKind::Input, "'simulate' is not available in this build yet"); });
}

}  // namespace bodymodel::app
