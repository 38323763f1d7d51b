#pragma once
// Test helpers for the sumo module: temporary folders with small SUMO nets built by netconvert,
// and the bundled scenarios' paths.

#include <filesystem>
#include <string>
#include <vector>

namespace crossplan::sumo::testing {

// A fresh, empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void write_file(const std::filesystem::path& path, const std::string& text);

// Runs netconvert on <stem>.nod.xml and <stem>.edg.xml in dir, writing <stem>.net.xml (no offset
// normalization, no turnarounds). Throws std::runtime_error when netconvert fails.
std::filesystem::path netconvert(const std::filesystem::path& dir, const std::string& stem);

// Writes <stem>.sumocfg in dir naming <stem>.net.xml and <stem>.rou.xml; returns its path.
std::filesystem::path write_sumocfg(const std::filesystem::path& dir, const std::string& stem);

// sumo_scenarios/<name> in the source tree.
std::filesystem::path scenario_dir(const std::string& name);

}  // namespace crossplan::sumo::testing

namespace crossplan::sumo::testing {

// The [scenario] keys of a scenario.ini (a minimal reader for these tests: "key = value" lines,
// ';' comments). Throws std::runtime_error when the file cannot be read.
struct ScenarioKeys {
  std::filesystem::path sumocfg;  // absolute
  std::string ego;
  std::vector<std::string> junctions;
  double ego_speed_mps = 0.0;
  double end_s = 0.0;
};
ScenarioKeys read_scenario_keys(const std::filesystem::path& scenario_dir);

}  // namespace crossplan::sumo::testing
