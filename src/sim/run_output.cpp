#include "crossplan/sim/run_output.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::sim {

using core::format_double;

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) {
    return nullptr;
  }
  return *value;
}

// CSV numbers: full precision, shortest round-trip text.
std::string number(double value) {
  return format_double(value);
}

}  // namespace

std::string to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kGoal:
      return "goal";
    case Outcome::kCrash:
      return "crash";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kEgoLost:
      return "ego_lost";
    case Outcome::kInterrupted:
      return "interrupted";
    case Outcome::kEgoStuck:
      return "ego_stuck";
    case Outcome::kSumoClosed:
      return "sumo_closed";
  }
  return "unknown";
}

nlohmann::ordered_json to_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["seed"] = s.seed;
  j["dt_s"] = s.dt_s;
  j["outcome"] = to_string(s.outcome);
  j["crashed"] = s.crashed;
  j["sumo_collisions"] = s.sumo_collisions;
  j["lane_box_overlaps"] = s.lane_box_overlaps;
  j["reached_goal"] = s.reached_goal;
  j["time_to_goal_s"] = optional_number(s.time_to_goal_s);
  j["normalized_reward"] = s.normalized_reward;
  j["min_gap_m"] = optional_number(s.min_gap_m);
  j["foe_hard_brakes"] = s.foe_hard_brakes;
  j["foe_emergency_brakes"] = s.foe_emergency_brakes;
  j["max_foe_decel_mps2"] = s.max_foe_decel_mps2;
  j["min_ego_speed_mps"] = s.min_ego_speed_mps;
  j["planning_steps"] = s.planning_steps;
  j["tree_resets"] = s.tree_resets;
  j["tree_empty_starts"] = s.tree_empty_starts;
  j["tree_approximate_matches"] = s.tree_approximate_matches;
  j["shield_interventions"] = s.shield_interventions;
  j["planning_ms_median"] = s.planning_ms_median;
  j["planning_ms_p95"] = s.planning_ms_p95;
  j["planning_ms_max"] = s.planning_ms_max;
  j["planning_cpu_ms_median"] = s.planning_cpu_ms_median;
  j["planning_cpu_ms_p95"] = s.planning_cpu_ms_p95;
  j["realtime_factor"] = s.realtime_factor;
  j["peak_rss_mb"] = s.peak_rss_mb;
  j["handover_time_s"] = s.handover_time_s;
  j["startup_s"] = s.startup_s;
  j["traffic"] = s.traffic;
  j["sumo_time_to_goal_s"] = optional_number(s.sumo_time_to_goal_s);
  j["replay_max_error_m"] = optional_number(s.replay_max_error_m);
  auto optional_int = [](const std::optional<int>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
  };
  j["replay_missing"] = optional_int(s.replay_missing);
  j["replayed_vehicles"] = optional_int(s.replayed_vehicles);
  j["replay_released"] = optional_int(s.replay_released);
  return j;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  // Unique per process: a second writer (a bug, or a user's second run) never shares it.
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      throw core::Error("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    throw core::Error("cannot write " + path.string() + ": " + ec.message());
  }
}

void write_summary(const std::filesystem::path& path, const RunSummary& summary) {
  write_file_atomically(path, to_json(summary).dump(2) + "\n");
}

void write_status(const std::filesystem::path& path, const std::string& status, double time_s,
                  int planning_steps) {
  nlohmann::ordered_json j;
  j["status"] = status;
  j["time_s"] = time_s;
  j["planning_steps"] = planning_steps;
  write_file_atomically(path, j.dump(2) + "\n");
}

void write_config_ini(const std::filesystem::path& path,
                      const std::vector<std::pair<std::string, std::string>>& settings) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> sections;
  for (const auto& [key, value] : settings) {
    const auto dot = key.find('.');
    CROSSPLAN_ASSERT(dot != std::string::npos, "setting without a section: " + key);
    const std::string section = key.substr(0, dot);
    if (!sections.count(section)) {
      order.push_back(section);
    }
    sections[section].emplace_back(key.substr(dot + 1), value);
  }
  std::ostringstream out;
  out << "; effective configuration of this run (crossplan run)\n";
  for (const auto& section : order) {
    out << "\n[" << section << "]\n";
    for (const auto& [key, value] : sections[section]) {
      out << key << " = " << value << "\n";
    }
  }
  write_file_atomically(path, out.str());
}

void write_paths_json(const std::filesystem::path& path, const road::PathSet& paths, int ego_path,
                      double step_m) {
  CROSSPLAN_ASSERT(step_m > 0.0, "sampling step must be positive");
  nlohmann::ordered_json j;
  j["junctions"] = paths.junctions;
  j["ego_path"] = ego_path >= 0 ? nlohmann::ordered_json(paths.paths.at(ego_path).id)
                                : nlohmann::ordered_json(nullptr);
  auto& list = j["paths"] = nlohmann::ordered_json::array();
  for (const auto& road_path : paths.paths) {
    nlohmann::ordered_json entry;
    entry["id"] = road_path.id;
    entry["from_edge"] = road_path.from_edge;
    entry["to_edge"] = road_path.to_edge;
    entry["area_entry_m"] = road_path.area_entry_m;
    entry["area_exit_m"] = road_path.area_exit_m;
    entry["leaves_area"] = road_path.leaves_area;
    entry["vclasses"] = road::vclass_names(road_path.vclasses);
    const double length = road_path.centreline.length();
    auto& points = entry["points"] = nlohmann::ordered_json::array();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_m)));
    for (int i = 0; i <= n; ++i) {
      const auto p = road_path.centreline.position(length * i / n);
      points.push_back({p.x(), p.y()});
    }
    list.push_back(std::move(entry));
  }
  write_file_atomically(path, j.dump() + "\n");
}

const char* TrajectoryWriter::header() {
  return "time_s,id,role,x_m,y_m,heading_rad,speed_mps,action_mps2,reward,plan_ms,tracked,"
         "intentions,shield";
}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path)
    : path_(path), out_(path, std::ios::trunc) {
  if (!out_) {
    throw core::Error("cannot write " + path.string());
  }
  out_ << header() << "\n";
  flush();
}

void TrajectoryWriter::write(const TrajectoryRow& row) {
  CROSSPLAN_ASSERT(row.id.find_first_of(",\n\"") == std::string::npos,
                   "vehicle id unusable in CSV: " + row.id);
  out_ << number(row.time_s) << ',' << row.id << ',' << (row.ego ? "ego" : "other") << ','
       << number(row.x_m) << ',' << number(row.y_m) << ',' << number(row.heading_rad) << ','
       << number(row.speed_mps) << ',';
  if (row.action_mps2) {
    out_ << number(*row.action_mps2);
  }
  out_ << ',';
  if (row.reward) {
    out_ << number(*row.reward);
  }
  out_ << ',';
  if (row.plan_ms) {
    out_ << number(*row.plan_ms);
  }
  out_ << ',';
  if (row.tracked) {
    out_ << *row.tracked;
  }
  out_ << ',';
  for (size_t i = 0; i < row.intentions.size(); ++i) {
    char probability[32];
    std::snprintf(probability, sizeof(probability), "%.6g", row.intentions[i].second);
    out_ << (i ? ";" : "") << row.intentions[i].first << '=' << probability;
  }
  out_ << ',' << row.shield << '\n';
}

void TrajectoryWriter::flush() {
  out_.flush();
  if (!out_) {
    throw core::Error("cannot write " + path_.string());
  }
}

}  // namespace crossplan::sim
