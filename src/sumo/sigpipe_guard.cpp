#include "sigpipe_guard.hpp"

namespace crossplan::sumo::detail {

SigpipeGuard::SigpipeGuard(bool active) {
  if (!active) {
    return;
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  active_ = ::sigaction(SIGPIPE, &ignore, &previous_) == 0;
}

SigpipeGuard::~SigpipeGuard() {
  if (active_) {
    ::sigaction(SIGPIPE, &previous_, nullptr);
  }
}

}  // namespace crossplan::sumo::detail
