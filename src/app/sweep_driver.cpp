// Running a sweep's plan (sweep_driver.hpp).
#include "sweep_driver.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"
#include "crossplan/sim/interrupt.hpp"
#include "crossplan/sim/sweep.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "crossplan/sim/sweep_results.hpp"
#include "run_settings.hpp"

extern char** environ;

namespace crossplan::app {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::optional<fs::path> FinishedRuns::find(const Settings& settings) const {
  const auto it = runs_.find(settings);
  return it == runs_.end() ? std::nullopt : std::optional<fs::path>(it->second);
}

void FinishedRuns::add(Settings settings, fs::path run_dir) {
  runs_.emplace(std::move(settings), std::move(run_dir));
}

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
  if (!o.replay_cache.empty()) {
    argv.insert(argv.end(), {"--replay-cache", o.replay_cache.string()});
  }
  return argv;
}

// Whether this process has exactly one thread (/proc/self/status): only then may a forked child
// go on running ordinary code.
bool single_threaded() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Threads:", 0) == 0) {
      return core::trim(line.substr(8)) == "1";
    }
  }
  return false;
}

// Starts one run by exec'ing this binary again (`args` is its argv). Returns its pid.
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

// The forked child of fork_run: its own process group, default SIGINT/SIGTERM actions (a signal
// that was blocked over the fork is delivered now), stdout and stderr to `log`, then the `run`
// command of this binary. Never returns.
[[noreturn]] void run_in_child(const std::vector<std::string>& args, const fs::path& log,
                               const sigset_t& parent_mask) {
  setpgid(0, 0);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  sigprocmask(SIG_SETMASK, &parent_mask, nullptr);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) {
    _exit(127);
  }
  close(fd);
  const Command* run = find_command("run");
  const int code = run == nullptr ? 3 : run_command(*run, {args.begin() + 2, args.end()});
  std::cout.flush();
  std::cerr.flush();
  std::exit(code);
}

// Starts one run in its own process group (terminal signals reach only the sweep, which
// forwards them once), stdout and stderr to `log`; `args` is the argv of `crossplan run ...`.
// Returns its pid. The run is forked, not exec'd, and calls the `run` command of this very
// process: the ~225 shared libraries libsumo pulls in are then loaded and relocated once per
// sweep instead of once per run (about 0.3 s of CPU per run, docs/results.md). libsumo's rule of
// one simulation per process still holds, since the sweep never starts one. A process with
// other threads cannot fork safely: then the run is exec'd as before.
pid_t start_run(const std::vector<std::string>& args, const fs::path& log) {
  if (!single_threaded()) {
    return spawn_run(args, log);
  }
  std::cout.flush();  // nothing buffered may be written twice, by the child too
  std::cerr.flush();
  std::fflush(nullptr);
  sigset_t interrupts;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  sigset_t parent_mask;
  sigprocmask(SIG_BLOCK, &interrupts, &parent_mask);  // no signal between fork and the child's
                                                      // handlers: it would be lost
  const pid_t pid = fork();
  if (pid == 0) {
    run_in_child(args, log, parent_mask);
  }
  const int fork_errno = errno;
  sigprocmask(SIG_SETMASK, &parent_mask, nullptr);
  if (pid < 0) {
    throw core::Error("sweep: cannot start crossplan run: " +
                      std::string(std::strerror(fork_errno)));
  }
  setpgid(pid, pid);  // also here, so that a signal forwarded at once reaches the group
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

fs::path run_dir(const SweepOptions& o, const sim::SweepRun& run) {
  return o.out / "runs" / run.id;
}

fs::path log_path(const SweepOptions& o, const sim::SweepRun& run) {
  return o.out / "logs" / (run.id + ".log");
}

FinishedRuns::Settings settings_of(const SweepOptions& o, const sim::SweepRun& run) {
  const std::vector<std::string> argv = run_arguments(o, run);
  return effective_run_settings({argv.begin() + 2, argv.end()});
}

// Records a run that ended with exit status `code` (its row; its settings in o.finished when it
// succeeded); returns whether it failed.
bool record(const SweepOptions& o, const sim::SweepRun& run, int code, sim::SweepResults& results,
            Progress& progress, const std::string& how) {
  const nlohmann::json summary =
      code == 0 ? read_summary(run_dir(o, run) / "summary.json") : nullptr;
  const bool ok = code == 0 && summary.is_object();
  const std::string error = ok ? "" : (code == 0 ? "no summary.json" : error_of(log_path(o, run)));
  results.append(run, code, error, summary);
  if (ok && o.finished != nullptr && how.empty()) {
    o.finished->add(settings_of(o, run), run_dir(o, run));
  }
  progress.finished(
      run, !ok,
      ok ? summary.value("outcome", "?") + how : "failed (exit " + std::to_string(code) + ")");
  return !ok;
}

// If o.finished holds a run of the same effective configuration: runs/<id> becomes a relative
// symbolic link to it, its log says so, and its row is recorded. Returns whether it did.
bool reuse(const SweepOptions& o, const sim::SweepRun& run, sim::SweepResults& results,
           Progress& progress, int& failed) {
  if (o.finished == nullptr) {
    return false;
  }
  const auto earlier = o.finished->find(settings_of(o, run));
  if (!earlier) {
    return false;
  }
  const fs::path link = run_dir(o, run);
  fs::remove_all(link);  // an earlier attempt's directory, or link (not followed)
  fs::create_directory_symlink(
      fs::relative(fs::absolute(*earlier), fs::absolute(link.parent_path())), link);
  std::ofstream(log_path(o, run)) << "crossplan sweep: reused the run " << earlier->string()
                                  << " (the same effective configuration and seed)\n";
  failed += record(o, run, 0, results, progress, " (reused)") ? 1 : 0;
  return true;
}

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
      if (!reuse(o, run, results, progress, failed)) {
        running[start_run(run_arguments(o, run), log_path(o, run))] = &run;
      }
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
    if (forwarded == 0) {  // else stopped by the sweep's signal: not recorded, done on resume
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      failed += record(o, run, code, results, progress, "") ? 1 : 0;
    }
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
    } else if (o.finished != nullptr && !fs::is_symlink(run_dir(o, run)) &&
               fs::is_regular_file(run_dir(o, run) / "summary.json")) {
      o.finished->add(settings_of(o, run), run_dir(o, run));  // done by an earlier invocation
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
