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
