#include "sim/support/run_binary.hpp"

#include "crossplan/sim/csv.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace crossplan::sim::testing {
std::string shell_quoted(const std::string& s) {
  std::string out(1, '\'');
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_text(path));
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("crossplan_sim_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path scenario_dir(const std::string& name) {
  return std::filesystem::path(CROSSPLAN_SOURCE_DIR) / "sumo_scenarios" / name;
}

ProcessResult run_crossplan(const std::vector<std::string>& args) {
  const auto dir = fresh_dir("process");
  std::string command =
      "SUMO_HOME=/usr/share/sumo " + shell_quoted(std::string(CROSSPLAN_BINARY_DIR) + "/crossplan");
  for (const auto& arg : args) {
    command.push_back(' ');
    command.append(shell_quoted(arg));
  }
  command.append(" >").append(shell_quoted((dir / "out").string()));
  command.append(" 2>").append(shell_quoted((dir / "err").string()));
  const int status = std::system(command.c_str());
  ProcessResult result;
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(dir / "out");
  result.err = read_text(dir / "err");
  std::filesystem::remove_all(dir);
  return result;
}

BackgroundRun::BackgroundRun(const std::vector<std::string>& args) {
  const std::string binary = std::string(CROSSPLAN_BINARY_DIR) + "/crossplan";
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ == 0) {
    ::setenv("SUMO_HOME", "/usr/share/sumo", 1);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
}

BackgroundRun::~BackgroundRun() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

bool BackgroundRun::poll_exit() {
  if (reaped_) {
    return true;
  }
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    reaped_ = true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return reaped_;
}

bool BackgroundRun::wait_for_planning_steps(const std::filesystem::path& dir, int steps) {
  while (!poll_exit()) {
    std::error_code ec;
    if (std::filesystem::exists(dir / "status.json", ec)) {
      const auto status = nlohmann::json::parse(read_text(dir / "status.json"), nullptr, false);
      if (!status.is_discarded() && status.value("planning_steps", 0) >= steps) {
        return true;
      }
    }
    ::usleep(20 * 1000);  // a poll interval, not a timing assumption
  }
  return false;
}

void BackgroundRun::signal(int signal) const {
  ::kill(pid_, signal);
}

int BackgroundRun::wait() {
  if (!reaped_) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return status_;
}

std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  if (std::getline(in, line)) {
    header = parse_csv_line(line);
  }
  while (std::getline(in, line)) {
    const auto cells = parse_csv_line(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size(); ++i) {
      row[header[i]] = i < cells.size() ? cells[i] : "";
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

const std::vector<std::string>& issue_summary_keys() {
  static const std::vector<std::string> keys = {"scenario",
                                                "seed",
                                                "dt_s",
                                                "outcome",
                                                "crashed",
                                                "sumo_collisions",
                                                "lane_box_overlaps",
                                                "reached_goal",
                                                "time_to_goal_s",
                                                "normalized_reward",
                                                "min_gap_m",
                                                "foe_hard_brakes",
                                                "foe_emergency_brakes",
                                                "max_foe_decel_mps2",
                                                "min_ego_speed_mps",
                                                "planning_steps",
                                                "tree_resets",
                                                "tree_empty_starts",
                                                "tree_approximate_matches",
                                                "shield_interventions",
                                                "planning_ms_median",
                                                "planning_ms_p95",
                                                "planning_ms_max",
                                                "planning_cpu_ms_median",
                                                "planning_cpu_ms_p95",
                                                "realtime_factor",
                                                "peak_rss_mb",
                                                "handover_time_s",
                                                "startup_s",
                                                "traffic",
                                                "sumo_time_to_goal_s",
                                                "replay_max_error_m",
                                                "replay_missing",
                                                "replayed_vehicles",
                                                "replay_released"};
  return keys;
}

}  // namespace crossplan::sim::testing
