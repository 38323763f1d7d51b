// crossplan: POMDP (ABT) planning of an automated vehicle through unsignalized SUMO junctions.
#include <algorithm>
#include <boost/program_options/errors.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "sumo_convention.hpp"

namespace crossplan::app {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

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

const std::vector<Command>& commands() {
  auto& all = registry();
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return all;
}

CommandRegistration::CommandRegistration(std::string name, std::string summary,
                                         CommandFunction run) {
  registry().push_back({std::move(name), std::move(summary), std::move(run)});
}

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
  const auto& all = commands();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Command& c) { return c.name == name; });
  if (it == all.end()) {
    std::cerr << "crossplan: unknown command '" << name << "'\n\n";
    print_usage(std::cerr);
    return 2;
  }
  try {
    return it->run(args);
  } catch (const crossplan::sim::Interrupted& e) {
    std::cerr << "crossplan " << name << ": " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const crossplan::core::Error& e) {
    std::cerr << "crossplan " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& e) {
    std::cerr << "crossplan " << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "crossplan " << name << ": internal error: " << e.what() << "\n";
    return 3;
  } catch (...) {
    // Libraries below us (SUMO's XML parser, Xerces) may throw types not derived from
    // std::exception; the code that calls them names the file where it can (sumo::World::start).
    std::cerr << "crossplan " << name << ": internal error: an exception of unknown type\n";
    return 3;
  }
}
