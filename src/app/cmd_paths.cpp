// `crossplan paths NET_OR_SCENARIO_DIR [--junctions ID,ID,...] [--format text|json|csv]`: the
// path set of an intersection area (issue 2): paths, conflict zones and priorities.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "command_line.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::app {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

// --run-in / --run-out are limited by the lanes' lengths anyway; beyond this they are typos.
constexpr double kMaxRunM = 10000.0;

std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream in(text);
  std::string id;
  while (std::getline(in, id, ',')) {
    const auto begin = id.find_first_not_of(" \t");
    const auto end = id.find_last_not_of(" \t");
    if (begin != std::string::npos) {
      ids.push_back(id.substr(begin, end - begin + 1));
    }
  }
  return ids;
}

const char* kind_name(road::ConflictKind kind) {
  switch (kind) {
    case road::ConflictKind::kCross:
      return "cross";
    case road::ConflictKind::kMerge:
      return "merge";
    case road::ConflictKind::kShare:
      return "share";
  }
  return "?";
}

const char* priority_name(road::Priority priority) {
  switch (priority) {
    case road::Priority::kA:
      return "a";
    case road::Priority::kB:
      return "b";
    case road::Priority::kNone:
      return "none";
  }
  return "?";
}

// Arc lengths 0, 1, 2, ... and the end.
std::vector<double> metre_samples(const geometry::Path& path) {
  std::vector<double> p;
  for (double s = 0.0; s < path.length(); s += 1.0) {
    p.push_back(s);
  }
  p.push_back(path.length());
  return p;
}

double round_to(double value, double unit) {
  return std::round(value / unit) * unit;
}

void print_json(const road::PathSet& set) {
  nlohmann::ordered_json paths = nlohmann::ordered_json::array();
  for (const road::RoadPath& path : set.paths) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const double p : metre_samples(path.centreline)) {
      const core::Vec2 xy = path.centreline.position(p);
      points.push_back({round_to(xy.x(), 1e-3), round_to(xy.y(), 1e-3)});
    }
    paths.push_back({{"id", path.id},
                     {"from_edge", path.from_edge},
                     {"to_edge", path.to_edge},
                     {"lanes", path.lanes},
                     {"length_m", round_to(path.centreline.length(), 1e-3)},
                     {"speed_limit_mps", path.speed_limit_mps},
                     {"leaves_area", path.leaves_area},
                     {"vclasses", road::vclass_names(path.vclasses)},
                     {"points", points}});
  }
  nlohmann::ordered_json conflicts = nlohmann::ordered_json::array();
  for (const road::Conflict& c : set.conflicts) {
    conflicts.push_back({{"a", set.paths[static_cast<size_t>(c.a)].id},
                         {"b", set.paths[static_cast<size_t>(c.b)].id},
                         {"kind", kind_name(c.kind)},
                         {"a_from_m", round_to(c.a_from_m, 1e-3)},
                         {"a_to_m", round_to(c.a_to_m, 1e-3)},
                         {"b_from_m", round_to(c.b_from_m, 1e-3)},
                         {"b_to_m", round_to(c.b_to_m, 1e-3)},
                         {"priority", priority_name(c.priority)}});
  }
  std::cout << nlohmann::ordered_json{{"paths", paths}, {"conflicts", conflicts}}.dump() << "\n";
}

void print_text(const road::PathSet& set) {
  std::string area;
  for (const std::string& id : set.junctions) {
    area += (area.empty() ? "" : ",") + id;
  }
  std::printf("area %s: %zu paths, %zu conflicts\n\n", area.c_str(), set.paths.size(),
              set.conflicts.size());
  for (size_t i = 0; i < set.paths.size(); ++i) {
    const road::RoadPath& path = set.paths[i];
    std::string lanes;
    for (const std::string& lane : path.lanes) {
      lanes += (lanes.empty() ? "" : " ") + lane;
    }
    const std::string classes = road::vclass_names(path.vclasses);
    const std::string only = classes == "all" ? "" : " (" + classes + " only)";
    std::printf("%3zu %-28s %s -> %s%s%s  %.1f m (area %.1f..%.1f)  %.2f m/s  q=%.3f\n    %s\n", i,
                path.id.c_str(), path.from_edge.c_str(), path.to_edge.c_str(),
                path.leaves_area ? "" : " (ends in the area)", only.c_str(),
                path.centreline.length(), path.area_entry_m, path.area_exit_m, path.speed_limit_mps,
                set.overlap_coefficient[i], lanes.c_str());
  }
  std::printf("\n");
  for (const road::Conflict& c : set.conflicts) {
    const std::string& a = set.paths[static_cast<size_t>(c.a)].id;
    const std::string& b = set.paths[static_cast<size_t>(c.b)].id;
    const char* who = c.priority == road::Priority::kA   ? a.c_str()
                      : c.priority == road::Priority::kB ? b.c_str()
                                                         : "none";
    std::printf("%-5s %s [%.1f, %.1f]  x  %s [%.1f, %.1f]  priority: %s\n", kind_name(c.kind),
                a.c_str(), c.a_from_m, c.a_to_m, b.c_str(), c.b_from_m, c.b_to_m, who);
  }
}

void print_csv(const road::PathSet& set) {
  std::printf("path,p_m,x_m,y_m,heading_rad,curvature_1pm\n");
  for (const road::RoadPath& path : set.paths) {
    for (const double p : metre_samples(path.centreline)) {
      const core::Vec2 xy = path.centreline.position(p);
      std::printf("%s,%.3f,%.3f,%.3f,%.5f,%.5f\n", path.id.c_str(), p, xy.x(), xy.y(),
                  path.centreline.heading_rad(p), path.centreline.curvature(p));
    }
  }
}

int run_paths(const std::vector<std::string>& args) {
  po::options_description options("crossplan paths NET_OR_SCENARIO_DIR [options]");
  std::string junctions_text;
  std::string format = "text";
  road::BuildOptions build;
  options.add_options()("help,h", "this help")(
      "junctions,j", po::value(&junctions_text),
      "the area: junction ids, comma-separated (default for a scenario: its scenario.ini's "
      "junctions, else the first junction where the ego must yield)")(
      "format,f", po::value(&format)->default_value("text"),
      "text | json (paths with points every metre, conflicts) | csv (one row per path point)")(
      "run-in", number("run-in", build.run_in_m, 0.0, kMaxRunM),
      "metres of the entry lane before the area")("run-out",
                                                  number("run-out", build.run_out_m, 0.0, kMaxRunM),
                                                  "metres of the exit lane after the area");
  std::string input;
  const po::variables_map vm = parse_command_line(args, options, &input);
  if (vm.count("help")) {
    std::cout << options
              << "\nNET_OR_SCENARIO_DIR: a .net.xml (then --junctions is required) or a scenario "
                 "directory with scenario.ini.\n";
    return 0;
  }
  if (input.empty()) {
    throw core::Error(
        "missing NET_OR_SCENARIO_DIR (e.g. crossplan paths sumo_scenarios/roundabout)");
  }
  if (format != "text" && format != "json" && format != "csv") {
    throw core::Error("--format " + format + ": expected text, json or csv");
  }
  std::vector<std::string> junctions = split_ids(junctions_text);
  if (vm.count("junctions") && junctions.empty()) {
    throw core::Error("--junctions is empty");
  }
  fs::path net_file = input;
  std::error_code ec;
  const bool scenario = fs::is_directory(input, ec) || fs::path(input).extension() == ".ini";
  std::vector<std::string> route;
  if (scenario) {
    const sim::ScenarioSpec spec = sim::read_scenario(input);
    net_file = spec.net_file;
    if (junctions.empty()) {
      junctions = spec.junctions;
    }
    if (junctions.empty()) {
      route = sim::ego_route_edges(spec);
    }
  } else if (junctions.empty()) {
    throw core::Error(input +
                      " is a bare net: name the area with --junctions ID,ID,... (or pass a "
                      "scenario directory)");
  }
  const road::Net net = road::read_net(net_file);
  if (junctions.empty()) {
    junctions = road::default_area(net, route);
  }
  const road::PathSet set = road::build_path_set(net, junctions, build);
  if (format == "json") {
    print_json(set);
  } else if (format == "csv") {
    print_csv(set);
  } else {
    print_text(set);
  }
  return 0;
}

const CommandRegistration kRegistration("paths",
                                        "list the paths and conflict zones of an intersection area",
                                        run_paths);

}  // namespace
}  // namespace crossplan::app
