// `crossplan version`: what this build is.
#include <iostream>

#include "command.hpp"

namespace crossplan::app {
namespace {

int run_version(const std::vector<std::string>& /*args*/) {
  std::cout << "crossplan 0.1.0\n";
  return 0;
}

const CommandRegistration kRegistration("version", "print the crossplan version", run_version);

}  // namespace
}  // namespace crossplan::app
