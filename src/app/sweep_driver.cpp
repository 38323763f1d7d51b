// Running a sweep's plan (sweep_driver.hpp).
#include "sweep_driver.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/sweep.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "crossplan/sim/sweep_results.hpp"

extern char** environ;

namespace crossplan::app {
namespace {

namespace fs = std::filesystem;

}  // namespace

fs::path results_path(const SweepOptions& o) {
  if (!o.sharded) {
    return o.out / "results.csv";
  }
  return o.out / ("results-shard-" + std::to_string(o.shard.index) + "-of-" +
                  std::to_string(o.shard.count) + ".csv");
}

namespace {

// argv of the `crossplan run` process of one run.
std::vector<std::string> run_arguments(const SweepOptions& o, const sim::SweepRun& run) {
  std::vector<std::string> argv = {"crossplan", "run"};
  if (run.ego_case) {
    argv.insert(argv.end(), {"--sumocfg", run.ego_case->sumocfg, "--ego", run.ego_case->ego});
    if (!run.ego_case->junctions.empty()) {
      argv.insert(argv.end(), {"--junctions", run.ego_case->junctions});
    }
  } else {
    argv.push_back(run.scenario);
  }
  argv.insert(argv.end(), {"--seed", std::to_string(run.seed)});
  for (const auto& set : o.spec.fixed_sets) {
    argv.insert(argv.end(), {"--set", set});
  }
  for (const auto& [key, value] : run.settings) {
    argv.insert(argv.end(), {"--set", key + "=" + value});
  }
  const fs::path dir = o.out / "runs" / run.id;
  argv.insert(argv.end(), {"--out", dir.string(), "--quiet", "--overwrite"});
  return argv;
}

// Starts one run in its own process group (terminal signals reach only the sweep, which
// forwards them once), stdout and stderr to `log`. Returns its pid.
pid_t spawn_run(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &files, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw core::Error("sweep: cannot start crossplan run: " + std::string(std::strerror(rc)));
  }
  return pid;
}

// The error a failed run reported: the last line of its log that says "error", else its last
// non-empty line.
std::string error_of(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  std::string last_error;
  while (std::getline(in, line)) {
    if (!core::trim(line).empty()) {
      last = core::trim(line);
      if (last.find("error") != std::string::npos) {
        last_error = last;
      }
    }
  }
  return last_error.empty() ? last : last_error;
}

nlohmann::json read_summary(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    return nullptr;
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

class Progress {
 public:
  Progress(std::size_t total, std::size_t already)
      : total_(total), done_(already), tty_(isatty(STDERR_FILENO) != 0) {}
  void finished(const sim::SweepRun& run, bool failed, const std::string& what) {
    ++done_;
    ++this_session_;
    failed_ += failed ? 1 : 0;
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    const double eta =
        elapsed / static_cast<double>(this_session_) * static_cast<double>(total_ - done_);
    std::string line = "sweep: " + std::to_string(done_) + "/" + std::to_string(total_) +
                       " runs, " + std::to_string(failed_) + " failed, ETA " + duration(eta);
    if (tty_) {
      const std::size_t width = 30;
      const std::size_t filled = total_ == 0 ? width : width * done_ / total_;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
                << line << "   " << std::flush;
    } else {
      std::cerr << line << " (" << run.id << ": " << what << ")\n";
    }
  }
  void end() const {
    if (tty_) {
      std::cerr << "\n";
    }
  }

 private:
  using clock = std::chrono::steady_clock;
  static std::string duration(double s) {
    const long total = static_cast<long>(s + 0.5);
    return std::to_string(total / 60) + "m" + std::to_string(total % 60) + "s";
  }
  std::size_t total_;
  std::size_t done_;
  std::size_t this_session_ = 0;
  std::size_t failed_ = 0;
  bool tty_;
  clock::time_point start_ = clock::now();
};

// Runs the plan's pending runs, at most o.jobs at once; returns the number that failed. On
// SIGINT/SIGTERM starts nothing new, forwards the signal to the running ones, waits for them
// and does not record them (a rerun does them again), then throws sim::Interrupted.
int execute(const SweepOptions& o, const std::vector<sim::SweepRun>& pending,
            sim::SweepResults& results, Progress& progress) {
  fs::create_directories(o.out / "logs");
  fs::create_directories(o.out / "runs");
  sim::InterruptScope interrupts;
  std::map<pid_t, const sim::SweepRun*> running;
  std::size_t next = 0;
  int failed = 0;
  int forwarded = 0;
  while (next < pending.size() || !running.empty()) {
    const int signal = sim::pending_interrupt();
    if (signal != 0 && forwarded == 0) {
      forwarded = signal;
      for (const auto& [pid, run] : running) {
        kill(pid, signal);
      }
    }
    while (signal == 0 && next < pending.size() && static_cast<int>(running.size()) < o.jobs) {
      const sim::SweepRun& run = pending[next++];
      running[spawn_run(run_arguments(o, run), o.out / "logs" / (run.id + ".log"))] = &run;
    }
    if (running.empty()) {
      break;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw core::Error("sweep: waitpid: " + std::string(std::strerror(errno)));
    }
    const auto it = running.find(pid);
    if (it == running.end()) {
      continue;
    }
    const sim::SweepRun& run = *it->second;
    running.erase(it);
    if (forwarded != 0) {
      continue;  // stopped by the sweep's signal: not recorded, done again on resume
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const nlohmann::json summary =
        code == 0 ? read_summary(o.out / "runs" / run.id / "summary.json") : nullptr;
    const bool ok = code == 0 && summary.is_object();
    const std::string error =
        ok ? "" : (code == 0 ? "no summary.json" : error_of(o.out / "logs" / (run.id + ".log")));
    results.append(run, code, error, summary);
    failed += ok ? 0 : 1;
    progress.finished(
        run, !ok,
        ok ? summary.value("outcome", "?") : "failed (exit " + std::to_string(code) + ")");
  }
  if (forwarded != 0) {
    progress.end();
    throw sim::Interrupted(forwarded);
  }
  return failed;
}

}  // namespace

int run_sweep_plan(const SweepOptions& o) {
  std::vector<sim::SweepRun> plan = o.spec.runs();
  if (o.sharded) {
    plan = sim::select_shard(plan, o.shard);
  }
  fs::create_directories(o.out);
  const auto lock = sim::lock_results(results_path(o));  // before the plan: one writer at a time
  sim::check_or_record_plan(o.out, o.spec, o.sharded ? o.shard.count : 0);
  sim::SweepResults results(results_path(o), o.spec.key_columns());
  std::vector<sim::SweepRun> pending;
  for (const auto& run : plan) {
    if (!results.done(run.id)) {
      pending.push_back(run);
    }
  }
  std::cerr << "sweep: " << plan.size() << " runs (" << plan.size() - pending.size()
            << " already in " << results_path(o).string() << "), " << o.jobs << " at once\n";
  Progress progress(plan.size(), plan.size() - pending.size());
  const int failed = execute(o, pending, results, progress);
  progress.end();
  std::cerr << "sweep: " << pending.size() - static_cast<std::size_t>(failed) << " runs done, "
            << failed << " failed; results in " << results_path(o).string() << "\n";
  return failed;
}

}  // namespace crossplan::app
