#pragma once
// A one-node Slurm cluster on localhost for the tests (issue 10): munged, slurmctld and slurmd
// from Debian's munge and slurm-wlm, configured in a directory of the test's own (slurm.conf,
// munge key and socket, state, spool, pid and log files), on two free TCP ports so that it
// cannot clash with another Slurm. The daemons are the test's children, each in its own process
// group and killed with the test process (PR_SET_PDEATHSIG); the destructor cancels every job and
// ends the daemons' process groups, also when the test fails. Needs root (slurmd runs the jobs).

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace crossplan::sim::testing {

class LocalSlurm {
 public:
  // Starts the three daemons and waits until the node is idle, at most `timeout_s` (a safety
  // limit against a hang; it returns as soon as the node is idle). Sets SLURM_CONF for this
  // process (so its children's sbatch, squeue, ... talk to this cluster). Throws
  // std::runtime_error with the reason and the daemons' logs when it cannot.
  explicit LocalSlurm(const std::filesystem::path& dir, double timeout_s = 120.0);
  ~LocalSlurm();
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  // Runs a Slurm client command line (sh syntax) against this cluster: its stdout (stderr is
  // dropped), and its exit status in *status when given.
  std::string client(const std::string& command, int* status = nullptr) const;

  // A job's states from `scontrol show job` (for an array: one per task, space-separated), e.g.
  // "COMPLETED" or "COMPLETED COMPLETED"; "" if Slurm does not know the job.
  std::string job_states(const std::string& job) const;

  // Polls until every task of `job` has ended (no PENDING/RUNNING/... state left), at most
  // `timeout_s` (a safety limit); returns the final states, or "" when the limit was reached.
  std::string wait_for_job(const std::string& job, double timeout_s) const;

  // The daemons' logs, for failure messages.
  std::string logs() const;

 private:
  void start(const std::vector<std::string>& argv, const std::filesystem::path& log);
  // Throws (naming the daemon and its exit status) if a daemon has ended.
  void check_alive();
  void wait_until(const std::string& what, double timeout_s, bool (LocalSlurm::*done)() const);
  bool munge_socket_exists() const;
  bool node_idle() const;
  void stop();
  std::filesystem::path dir_;
  struct Daemon {
    std::string name;
    pid_t pid;  // also its process group
  };
  std::vector<Daemon> daemons_;  // in start order: munged, slurmctld, slurmd
};

}  // namespace crossplan::sim::testing
