#include "crossplan/sim/interrupt.hpp"

#include <csignal>

namespace crossplan::sim {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void record_signal(int signal) {
  if (g_signal == 0) {
    g_signal = signal;
  }
}

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

}  // namespace

InterruptScope::InterruptScope() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: SUMO's and libtraci's blocking calls continue; SA_RESETHAND: a second signal
  // takes the default action (ends the process).
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int pending_interrupt() {
  return static_cast<int>(g_signal);
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal);
  }
}

Interrupted::Interrupted(int signal)
    : core::Error("interrupted by " + signal_name(signal) +
                  " before the run started; nothing was written"),
      signal_(signal) {}

}  // namespace crossplan::sim
