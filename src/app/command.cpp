// The command registry and the one mapping from a command's exceptions to exit statuses
// (command.hpp), shared by main() and the sweep's forked runs.
#include "command.hpp"

#include <algorithm>
#include <boost/program_options/errors.hpp>
#include <exception>
#include <iostream>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/interrupt.hpp"

namespace crossplan::app {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> all;
  return all;
}

}  // namespace

const std::vector<Command>& commands() {
  auto& all = registry();
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return all;
}

const Command* find_command(const std::string& name) {
  const auto& all = commands();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Command& c) { return c.name == name; });
  return it == all.end() ? nullptr : &*it;
}

CommandRegistration::CommandRegistration(std::string name, std::string summary, CommandFunction run,
                                         bool forks_runs) {
  registry().push_back({std::move(name), std::move(summary), std::move(run), forks_runs});
}

int run_command(const Command& command, const std::vector<std::string>& args) {
  const std::string& name = command.name;
  try {
    return command.run(args);
  } catch (const sim::Interrupted& e) {
    std::cerr << "crossplan " << name << ": " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const core::Error& e) {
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

}  // namespace crossplan::app
