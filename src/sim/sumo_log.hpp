#pragma once
// SUMO's own messages about a vehicle. crossplan starts SUMO with --no-warnings and
// --error-log FILE (sumo::WorldOptions::error_log): SUMO's warnings and errors go to that file
// only, which SUMO writes out when it closes (read it after World::close()).

#include <filesystem>
#include <string>
#include <vector>

namespace crossplan::sim {

// The lines of the log that name the vehicle (SUMO quotes ids: "Vehicle 'ego' ..."), in order;
// none if the file does not exist.
std::vector<std::string> sumo_log_lines_about(const std::filesystem::path& log,
                                              const std::string& vehicle_id);

// Those lines for a message: "; SUMO said about 'ego': <line> | <line>" with at most max_lines
// lines (then "(N more in FILE)"), or "" when SUMO said nothing about it.
std::string sumo_said_about(const std::filesystem::path& log, const std::string& vehicle_id,
                            std::size_t max_lines = 5);

}  // namespace crossplan::sim
