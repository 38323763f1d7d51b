// crossplan: POMDP (ABT) planning of an automated vehicle through unsignalized SUMO junctions.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "crossplan/core/error.hpp"
#include "huge_page_heap.hpp"
#include "sumo_convention.hpp"

namespace crossplan::app {
namespace {

void print_usage(std::ostream& out) {
  out << "usage: crossplan COMMAND [options]\n\ncommands:\n";
  for (const auto& command : commands()) {
    out << "  " << command.name << std::string(16 - std::min<size_t>(15, command.name.size()), ' ')
        << command.summary << "\n";
  }
  out << "\n`crossplan COMMAND --help` describes a command's options.\n"
         "`crossplan -c SCENARIO --seed N --output-prefix P` is `crossplan run SCENARIO --seed N "
         "--out <P>crossplan` (SUMO's batch form, as tools/runSeeds.py calls it).\n";
}

}  // namespace

}  // namespace crossplan::app

int main(int argc, char** argv) {
  using namespace crossplan::app;
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  if (is_sumo_convention(name)) {  // `crossplan -c CFG --seed N --output-prefix P`, as sumo
    try {
      args = run_arguments_from_sumo_convention(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const crossplan::core::Error& e) {
      std::cerr << "crossplan: error: " << e.what() << "\n";
      return 2;
    }
    name = "run";
  }
  const Command* command = find_command(name);
  if (command == nullptr) {
    std::cerr << "crossplan: unknown command '" << name << "'\n\n";
    print_usage(std::cerr);
    return 2;
  }
  if (command->forks_runs) {
    reexec_with_huge_page_heap(argv);
  }
  return run_command(*command, args);
}
