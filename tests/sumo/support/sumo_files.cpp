#include "sumo/support/sumo_files.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace crossplan::sumo::testing {

TempDir::TempDir(const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("crossplan-sumo-test-" + tag + "-" + std::to_string(::getpid()) + "-" +
           std::to_string(counter.fetch_add(1)));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

std::filesystem::path netconvert(const std::filesystem::path& dir, const std::string& stem) {
  const std::filesystem::path net = dir / (stem + ".net.xml");
  const std::string command = "SUMO_HOME=/usr/share/sumo netconvert --node-files '" +
                              (dir / (stem + ".nod.xml")).string() + "' --edge-files '" +
                              (dir / (stem + ".edg.xml")).string() + "' --output-file '" +
                              net.string() +
                              "' --offset.disable-normalization true --no-turnarounds true "
                              "--no-warnings true > '" +
                              (dir / "netconvert.log").string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw std::runtime_error("netconvert failed: " + command);
  }
  return net;
}

std::filesystem::path write_sumocfg(const std::filesystem::path& dir, const std::string& stem) {
  const std::filesystem::path cfg = dir / (stem + ".sumocfg");
  write_file(cfg, "<configuration><input><net-file value=\"" + stem +
                      ".net.xml\"/><route-files value=\"" + stem +
                      ".rou.xml\"/></input></configuration>\n");
  return cfg;
}

std::filesystem::path scenario_dir(const std::string& name) {
  return std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / name;
}

}  // namespace crossplan::sumo::testing

namespace crossplan::sumo::testing {

namespace {
std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}
}  // namespace

ScenarioKeys read_scenario_keys(const std::filesystem::path& scenario_dir) {
  std::ifstream in(scenario_dir / "scenario.ini");
  if (!in) {
    throw std::runtime_error("cannot read " + (scenario_dir / "scenario.ini").string());
  }
  ScenarioKeys keys;
  std::string section;
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find(';')));
    if (line.empty()) {
      continue;
    }
    if (line.front() == '[') {
      section = line;
      continue;
    }
    const auto eq = line.find('=');
    if (section != "[scenario]" || eq == std::string::npos) {
      continue;
    }
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (key == "sumocfg") {
      keys.sumocfg = scenario_dir / value;
    } else if (key == "ego") {
      keys.ego = value;
    } else if (key == "junctions") {
      std::size_t start = 0;
      while (start <= value.size()) {
        const auto comma = value.find(',', start);
        const std::string id = trim(
            value.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (!id.empty()) {
          keys.junctions.push_back(id);
        }
        if (comma == std::string::npos) {
          break;
        }
        start = comma + 1;
      }
    } else if (key == "ego_speed_mps") {
      keys.ego_speed_mps = std::stod(value);
    } else if (key == "end_s") {
      keys.end_s = std::stod(value);
    }
  }
  return keys;
}

}  // namespace crossplan::sumo::testing
