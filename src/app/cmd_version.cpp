// `crossplan version`: what this build is.
#include <iostream>

#include "command.hpp"
#include "command_line.hpp"

namespace crossplan::app {
namespace {

int run_version(const std::vector<std::string>& args) {
  po::options_description options("crossplan version");
  options.add_options()("help,h", "this help");
  if (parse_command_line(args, options, nullptr).count("help")) {
    std::cout << options;
    return 0;
  }
  std::cout << "crossplan 0.1.0\n";
  return 0;
}

const CommandRegistration kRegistration("version", "print the crossplan version", run_version);

}  // namespace
}  // namespace crossplan::app
