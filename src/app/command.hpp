#pragma once
// The `crossplan` subcommands. Each src/app/cmd_*.cpp defines one command and registers it with
// a file-scope `CommandRegistration`; main.cpp dispatches on the first argument.

#include <functional>
#include <string>
#include <vector>

namespace crossplan::app {

// args: the arguments after the command name. Returns the process exit status. Throws
// core::Error for bad input (main prints it and exits 2) and boost::program_options errors.
using CommandFunction = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string name;
  std::string summary;  // one line, shown by `crossplan --help`
  CommandFunction run;
};

// All registered commands, sorted by name.
const std::vector<Command>& commands();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandFunction run);
};

}  // namespace crossplan::app
