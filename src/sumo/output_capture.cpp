#include "output_capture.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace crossplan::sumo::detail {
namespace {
void flush_standard_streams() {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
}
}  // namespace

OutputCapture::OutputCapture(int fd) : fd_(fd) {
  std::string pattern = (std::filesystem::temp_directory_path() / "crossplan-sumo-XXXXXX").string();
  file_fd_ = ::mkstemp(pattern.data());
  if (file_fd_ < 0) {
    return;
  }
  ::unlink(pattern.c_str());  // the descriptor keeps the file alive; nothing is left behind
  flush_standard_streams();
  saved_fd_ = ::dup(fd_);
  if (saved_fd_ < 0 || ::dup2(file_fd_, fd_) < 0) {
    if (saved_fd_ >= 0) {
      ::close(saved_fd_);
      saved_fd_ = -1;
    }
    ::close(file_fd_);
    file_fd_ = -1;
  }
}

OutputCapture::~OutputCapture() {
  finish();
}

std::string OutputCapture::finish() {
  if (saved_fd_ < 0) {
    return text_;
  }
  flush_standard_streams();
  ::dup2(saved_fd_, fd_);
  ::close(saved_fd_);
  saved_fd_ = -1;
  if (::lseek(file_fd_, 0, SEEK_SET) == 0) {
    char buffer[4096];
    ssize_t n = 0;
    while ((n = ::read(file_fd_, buffer, sizeof buffer)) > 0) {
      text_.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(file_fd_);
  file_fd_ = -1;
  while (!text_.empty() && (text_.back() == '\n' || text_.back() == '\r' || text_.back() == ' ')) {
    text_.pop_back();
  }
  return text_;
}

std::string OutputCapture::peek() const {
  std::string text;
  if (saved_fd_ < 0) {
    return text;
  }
  char buffer[4096];
  off_t offset = 0;
  ssize_t n = 0;
  while ((n = ::pread(file_fd_, buffer, sizeof buffer, offset)) > 0) {
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
  return text;
}

}  // namespace crossplan::sumo::detail
