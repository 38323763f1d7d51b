#pragma once
// Ignores SIGPIPE while an object lives (when active). libtraci 1.15 writes to its socket after
// a failed connection or a dead SUMO and would be killed by SIGPIPE; with the signal ignored, the
// write fails and libtraci throws instead ("send failed: Broken pipe"). Process-wide: the
// previous disposition is restored afterwards.

#include <csignal>

namespace crossplan::sumo::detail {

class SigpipeGuard {
 public:
  explicit SigpipeGuard(bool active);
  ~SigpipeGuard();
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  bool active_ = false;
  struct sigaction previous_ {};
};

}  // namespace crossplan::sumo::detail
