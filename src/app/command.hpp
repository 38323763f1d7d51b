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
  bool forks_runs = false;  // runs many `crossplan run`s in forked children (huge_page_heap.hpp)
};

// All registered commands, sorted by name.
const std::vector<Command>& commands();

// The registered command called `name`, or nullptr.
const Command* find_command(const std::string& name);

// Runs the command and returns its exit status; an exception it throws is printed to stderr
// ("crossplan NAME: error: ...") and mapped to the status: 128 + the signal for
// sim::Interrupted, 2 for core::Error and bad options, 3 for anything else (an internal error).
int run_command(const Command& command, const std::vector<std::string>& args);

struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandFunction run,
                      bool forks_runs = false);
};

}  // namespace crossplan::app
