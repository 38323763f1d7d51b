#include "sumo_log.hpp"

#include <fstream>

namespace crossplan::sim {

std::vector<std::string> sumo_log_lines_about(const std::filesystem::path& log,
                                              const std::string& vehicle_id) {
  std::vector<std::string> lines;
  std::ifstream in(log);
  const std::string quoted = "'" + vehicle_id + "'";
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(quoted) != std::string::npos) {
      lines.push_back(line);
    }
  }
  return lines;
}

std::string sumo_said_about(const std::filesystem::path& log, const std::string& vehicle_id,
                            std::size_t max_lines) {
  const std::vector<std::string> lines = sumo_log_lines_about(log, vehicle_id);
  if (lines.empty()) {
    return "";
  }
  std::string out = "; SUMO said about '" + vehicle_id + "': ";
  for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i) {
    out += (i ? " | " : "") + lines[i];
  }
  if (lines.size() > max_lines) {
    out += " (" + std::to_string(lines.size() - max_lines) + " more in " + log.string() + ")";
  }
  return out;
}

}  // namespace crossplan::sim
