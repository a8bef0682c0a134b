#pragma once
// Each subcommand of the `bodymodel` program lives in its own cmd_<name>.cpp and adds
// itself to the CLI11 app here. A subcommand's callback does its work or throws
// bodymodel::Error; main() turns errors into messages and exit codes.
#include <CLI/CLI.hpp>

namespace bodymodel::app {

void addCheckCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addBuildCommand(CLI::App& app);
void addInspectCommand(CLI::App& app);
void addPoseCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
// `bodymodel help [COMMAND]`: the help of the program or of one command.
void addHelpCommand(CLI::App& app);

}  // namespace bodymodel::app
