// `bodymodel help [COMMAND]`: the same text as `bodymodel [COMMAND] --help`.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "bodymodel/error.hpp"
#include "commands.hpp"

namespace bodymodel::app {

void addHelpCommand(CLI::App& app) {
  auto command = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("help", "show the help of the program or of one command: bodymodel help build");
  sub->add_option("COMMAND", *command, "the command to explain");
  sub->callback([&app, command] {
    if (command->empty()) return fmt::print("{}", app.help());
    for (const CLI::App* c : app.get_subcommands({}))
      if (c->get_name() == *command && c->get_name() != "help") return fmt::print("{}", c->help());
    throwInputError({"command line", 0, 0}, fmt::format("no command '{}'; expected check, build, inspect, pose or simulate", *command));
  });
}

}  // namespace bodymodel::app
