#include "sim/support/local_slurm.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

namespace fs = std::filesystem;
using steady = std::chrono::steady_clock;

// Two distinct TCP ports nobody listens on now (the kernel's choice for port 0; both sockets
// are held until both are chosen).
std::pair<int, int> free_ports() {
  int ports[2] = {0, 0};
  int sockets[2] = {-1, -1};
  for (int i = 0; i < 2; ++i) {
    sockets[i] = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof(address);
    if (sockets[i] < 0 ||
        ::bind(sockets[i], reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
        ::getsockname(sockets[i], reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      throw std::runtime_error("LocalSlurm: no free TCP port");
    }
    ports[i] = ntohs(address.sin_port);
  }
  ::close(sockets[0]);
  ::close(sockets[1]);
  return {ports[0], ports[1]};
}

std::string user_name() {
  const passwd* pw = ::getpwuid(::getuid());
  return pw != nullptr ? pw->pw_name : "root";
}

// One line `key=value` per entry.
std::string conf_lines(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::ostringstream out;
  for (const auto& [key, value] : entries) {
    out << key << '=' << value << '\n';
  }
  return out.str();
}

std::string slurm_conf(const fs::path& dir, int ctld_port, int d_port) {
  const std::string d = dir.string();
  const std::string user = user_name();
  const long cpus = std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
  std::string text = conf_lines({{"ClusterName", "crossplantest"},
                                 {"SlurmctldHost", "localhost"},
                                 {"SlurmctldPort", std::to_string(ctld_port)},
                                 {"SlurmdPort", std::to_string(d_port)},
                                 {"SlurmUser", user},
                                 {"SlurmdUser", user},
                                 {"AuthType", "auth/munge"},
                                 {"CredType", "cred/munge"},
                                 {"AuthInfo", "socket=" + d + "/munge/munge.socket"},
                                 {"StateSaveLocation", d + "/state"},
                                 {"SlurmdSpoolDir", d + "/spool"},
                                 {"SlurmctldPidFile", d + "/slurmctld.pid"},
                                 {"SlurmdPidFile", d + "/slurmd.pid"},
                                 {"SlurmctldLogFile", d + "/log/slurmctld.log"},
                                 {"SlurmdLogFile", d + "/log/slurmd.log"},
                                 {"ProctrackType", "proctrack/linuxproc"},
                                 {"TaskPlugin", "task/none"},
                                 {"JobAcctGatherType", "jobacct_gather/none"},
                                 {"AccountingStorageType", "accounting_storage/none"},
                                 {"JobCompType", "jobcomp/none"},
                                 {"MpiDefault", "none"},
                                 {"SchedulerType", "sched/builtin"},
                                 {"SelectType", "select/cons_tres"},
                                 {"SelectTypeParameters", "CR_CPU"},
                                 {"ReturnToService", "2"},
                                 {"MailProg", "/bin/true"}});
  text.append("NodeName=localhost NodeAddr=127.0.0.1 CPUs=")
      .append(std::to_string(cpus))
      .append(" State=UNKNOWN\n");
  text.append("PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n");
  return text;
}

void run_or_throw(const std::string& command) {
  if (std::system((command + " > /dev/null 2>&1").c_str()) != 0) {
    throw std::runtime_error("LocalSlurm: `" + command + "` failed");
  }
}

// Polls `done` every 200 ms until it holds (true) or `timeout_s` has passed (false).
bool poll(const std::function<bool()>& done, double timeout_s) {
  const auto end = steady::now() + std::chrono::duration<double>(timeout_s);
  while (steady::now() < end) {
    if (done()) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return done();
}

}  // namespace

LocalSlurm::LocalSlurm(const fs::path& dir, double timeout_s) : dir_(dir) {
  for (const char* sub : {"munge", "state", "spool", "log"}) {
    fs::create_directories(dir_ / sub);
  }
  fs::permissions(dir_ / "munge", fs::perms::owner_all);  // munged insists on 0700
  const fs::path conf = dir_ / "slurm.conf";
  const auto [ctld_port, d_port] = free_ports();
  std::ofstream(conf) << slurm_conf(dir_, ctld_port, d_port);
  setenv("SLURM_CONF", conf.c_str(), 1);
  const std::string munge = (dir_ / "munge").string();
  try {
    for (const char* tool : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "scontrol",
                             "squeue", "scancel", "sinfo"}) {
      if (std::system(("command -v " + std::string(tool) + " > /dev/null 2>&1").c_str()) != 0) {
        throw std::runtime_error(std::string("LocalSlurm: ") + tool +
                                 " is not installed (tools/setup installs slurm-wlm and munge)");
      }
    }
    run_or_throw("mungekey -c -b 1024 -k " + shell_quoted(munge + "/munge.key"));
    start({"munged", "-F", "-f", "--socket=" + munge + "/munge.socket",
           "--key-file=" + munge + "/munge.key", "--pid-file=" + munge + "/munged.pid",
           "--log-file=" + munge + "/munged.log", "--seed-file=" + munge + "/munged.seed"},
          dir_ / "log" / "munged.out");
    wait_until("munged did not create its socket", timeout_s, &LocalSlurm::munge_socket_exists);
    start({"slurmctld", "-D", "-c", "-f", conf.string()}, dir_ / "log" / "slurmctld.out");
    start({"slurmd", "-D", "-N", "localhost", "-f", conf.string()}, dir_ / "log" / "slurmd.out");
    wait_until("the node did not become idle", timeout_s, &LocalSlurm::node_idle);
  } catch (const std::runtime_error& e) {
    const std::string why =
        std::string(e.what()) + "\n" +
        (daemons_.size() == 3 ? "sinfo -N: " + client("sinfo -N") + "\n" : std::string()) + logs();
    stop();
    throw std::runtime_error(why);
  }
}

LocalSlurm::~LocalSlurm() {
  stop();
}

bool LocalSlurm::munge_socket_exists() const {
  return fs::exists(dir_ / "munge" / "munge.socket");
}

bool LocalSlurm::node_idle() const {
  return client("sinfo -h -n localhost -o %T") == "idle\n";
}

void LocalSlurm::wait_until(const std::string& what, double timeout_s,
                            bool (LocalSlurm::*done)() const) {
  if (!poll(
          [&] {
            check_alive();
            return (this->*done)();
          },
          timeout_s)) {
    throw std::runtime_error("LocalSlurm: " + what + " within " + std::to_string(timeout_s) + " s");
  }
}

void LocalSlurm::check_alive() {
  for (auto& d : daemons_) {
    int status = 0;
    if (d.pid > 0 && ::waitpid(d.pid, &status, WNOHANG) == d.pid) {
      const std::string how = WIFEXITED(status)
                                  ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                  : "was killed by signal " + std::to_string(WTERMSIG(status));
      const std::string name = d.name;
      ::kill(-d.pid, SIGKILL);  // whatever it left in its group
      d.pid = -1;
      throw std::runtime_error("LocalSlurm: " + name + " " + how);
    }
  }
}

void LocalSlurm::stop() {
  if (daemons_.size() >= 2 && daemons_[1].pid > 0) {  // slurmctld is up: cancel what is left
    client("scancel --user=" + shell_quoted(user_name()));
    poll([&] { return client("squeue -h").empty(); }, 60.0);
  }
  for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) {  // slurmd first
    if (it->pid <= 0) {
      continue;
    }
    ::kill(-it->pid, SIGTERM);
    bool reaped = false;
    poll([&] { return reaped = reaped || ::waitpid(it->pid, nullptr, WNOHANG) == it->pid; }, 30.0);
    ::kill(-it->pid, SIGKILL);  // the group's rest, or the daemon itself if it did not end
    if (!reaped) {
      ::waitpid(it->pid, nullptr, 0);
    }
  }
  daemons_.clear();
  unsetenv("SLURM_CONF");
}

void LocalSlurm::start(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0) {
    throw std::runtime_error("LocalSlurm: cannot open " + log.string());
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test process
    if (::getppid() != parent) {
      ::_exit(127);
    }
    ::dup2(in, STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out);
  ::close(in);
  if (pid < 0) {
    throw std::runtime_error("LocalSlurm: cannot fork for " + args[0]);
  }
  ::setpgid(pid, pid);  // also here, so that the group exists before either side goes on
  daemons_.push_back({args[0], pid});
}

std::string LocalSlurm::client(const std::string& command, int* status) const {
  const std::string line =
      "SLURM_CONF=" + shell_quoted((dir_ / "slurm.conf").string()) + " " + command + " 2>/dev/null";
  FILE* pipe = ::popen(line.c_str(), "r");
  std::string out;
  if (pipe != nullptr) {
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
      out.append(buffer, n);
    }
    const int rc = ::pclose(pipe);
    if (status != nullptr) {
      *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    }
  }
  return out;
}

std::string LocalSlurm::job_states(const std::string& job) const {
  std::istringstream in(client("scontrol -o show job " + shell_quoted(job)));
  std::ostringstream states;
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("JobState=");
    if (at != std::string::npos) {
      const std::size_t from = at + 9;
      states << (first ? "" : " ") << line.substr(from, line.find(' ', from) - from);
      first = false;
    }
  }
  return states.str();
}

std::string LocalSlurm::wait_for_job(const std::string& job, double timeout_s) const {
  static const std::set<std::string> live = {"PENDING",   "CONFIGURING", "RUNNING", "COMPLETING",
                                             "SUSPENDED", "REQUEUED",    "RESIZING"};
  std::string states;
  const bool ended = poll(
      [&] {
        states = job_states(job);
        std::istringstream in(states);
        for (std::string s; in >> s;) {
          if (live.count(s) != 0) {
            return false;
          }
        }
        return !states.empty();
      },
      timeout_s);
  return ended ? states : "";
}

std::string LocalSlurm::logs() const {
  std::ostringstream text;
  for (const char* file : {"log/slurmctld.log", "log/slurmd.log", "log/slurmctld.out",
                           "log/slurmd.out", "munge/munged.log", "log/munged.out"}) {
    if (fs::exists(dir_ / file)) {
      text << "---- " << (dir_ / file).string() << "\n" << read_text(dir_ / file);
    }
  }
  return text.str();
}

}  // namespace crossplan::sim::testing
