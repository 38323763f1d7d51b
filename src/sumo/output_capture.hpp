#pragma once
// Captures what is written to one of the process's standard file descriptors (1 = stdout,
// 2 = stderr) while an object lives. SUMO reports load errors only on stderr (libsumo's exception
// then just says "Process Error", and --error-log is honoured only by the first load in a
// process), and libtraci prints its connection retries on stdout; the Worlds capture both around
// starting SUMO, to pass SUMO's message on and keep library code silent. Process-wide: output of
// other threads during the capture is captured too, and a SUMO child process started meanwhile
// keeps writing into the (deleted) capture file for its lifetime.

#include <string>

namespace crossplan::sumo::detail {

class OutputCapture {
 public:
  explicit OutputCapture(int fd);  // starts capturing; if that fails, captures nothing
  ~OutputCapture();                // restores the descriptor if finish() was not called
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;

  // Restores the descriptor and returns everything captured (trailing whitespace removed).
  std::string finish();

  // What has been captured so far, while capturing (empty after finish()).
  std::string peek() const;

 private:
  int fd_;
  int saved_fd_ = -1;
  int file_fd_ = -1;
  std::string text_;
};

}  // namespace crossplan::sumo::detail
