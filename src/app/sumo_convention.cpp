// SUMO's batch calling convention as `crossplan run` arguments (sumo_convention.hpp).
#include "sumo_convention.hpp"

#include "crossplan/core/error.hpp"

namespace crossplan::app {

bool is_sumo_convention(const std::string& first_argument) {
  return first_argument == "-c" || first_argument == "--configuration-file";
}

std::vector<std::string> run_arguments_from_sumo_convention(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  std::string config;
  std::string prefix;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (is_sumo_convention(a) || a == "--output-prefix") {
      if (!has_value) {
        throw core::Error(a + " needs a value");
      }
      (a == "--output-prefix" ? prefix : config) = args[++i];
    } else {
      out.push_back(a);
    }
  }
  if (config.empty()) {
    throw core::Error("-c needs a scenario.ini or a scenario directory");
  }
  if (config.size() >= 8 && config.compare(config.size() - 8, 8, ".sumocfg") == 0) {
    throw core::Error("-c " + config +
                      ": crossplan needs to know the ego; give a scenario.ini that names the "
                      "sumocfg and the ego (README § Scenarios), or use crossplan run --sumocfg "
                      "FILE --ego ID");
  }
  out.insert(out.begin(), config);
  if (!prefix.empty()) {
    out.insert(out.end(), {"--out", prefix + "crossplan"});
  }
  return out;
}

}  // namespace crossplan::app
