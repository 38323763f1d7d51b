#pragma once
// Captures what is written to the process's stderr (file descriptor 2) while an object lives.
// SUMO reports load errors only on stderr (libsumo's exception then just says "Process Error",
// and --error-log is honoured only by the first load in a process), so the libsumo World
// captures stderr around Simulation::load to pass SUMO's message on. Process-wide: output of
// other threads during the capture is captured too.

#include <string>

namespace crossplan::sumo::detail {

class StderrCapture {
 public:
  StderrCapture();   // starts capturing; if that fails, captures nothing (text() stays empty)
  ~StderrCapture();  // restores stderr if finish() was not called
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr and returns everything captured (trailing whitespace removed).
  std::string finish();

 private:
  int saved_fd_ = -1;
  int file_fd_ = -1;
  std::string text_;
};

}  // namespace crossplan::sumo::detail
