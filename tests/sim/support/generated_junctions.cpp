#include "sim/support/generated_junctions.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

// Runs tools/<tool> with /usr/bin/python3 (SUMO_HOME set) and returns its stdout; stderr goes to
// a file that is quoted in the exception when the tool fails.
std::string run_tool(const std::string& tool, const std::vector<std::string>& args) {
  const auto dir = fresh_dir("tool");
  std::string command = "SUMO_HOME=/usr/share/sumo /usr/bin/python3 " +
                        shell_quoted(std::string(CROSSPLAN_SOURCE_DIR) + "/tools/" + tool);
  for (const auto& arg : args) {
    command.append(" ").append(shell_quoted(arg));
  }
  command.append(" 2>").append(shell_quoted((dir / "err").string()));
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    throw std::runtime_error("cannot run " + command);
  }
  std::string out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    out += buffer.data();
  }
  const int status = pclose(pipe);
  const std::string err = read_text(dir / "err");
  std::filesystem::remove_all(dir);
  if (status != 0) {
    throw std::runtime_error(command + " failed:\n" + err);
  }
  return out;
}

}  // namespace

std::string JunctionLayout::name() const {
  return kind == "roundabout" ? kind + std::to_string(arms) : kind;
}

void generate_junction(const JunctionLayout& layout, int net_seed,
                       const std::filesystem::path& out) {
  std::vector<std::string> args = {"--layout", layout.kind, "--seed", std::to_string(net_seed),
                                   "--out",    out.string()};
  if (layout.kind == "roundabout") {
    args.insert(args.end(), {"--arms", std::to_string(layout.arms)});
  }
  run_tool("gen_junction", args);
}

nlohmann::json sumo_driver_time(const std::filesystem::path& scenario,
                                const std::filesystem::path& paths_json, int seed) {
  return nlohmann::json::parse(run_tool(
      "sumo_driver_time",
      {scenario.string(), "--paths", paths_json.string(), "--seed", std::to_string(seed)}));
}

int env_count(const char* name, int fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') {
    return fallback;
  }
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1 || value > 10000) {
    throw std::runtime_error(std::string(name) + " must be a positive integer, got '" + text + "'");
  }
  return static_cast<int>(value);
}

}  // namespace crossplan::sim::testing
