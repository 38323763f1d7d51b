#include "crossplan/sim/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string read_holder(int fd) {
  char buffer[256] = {};
  const ssize_t n = pread(fd, buffer, sizeof buffer - 1, 0);
  std::string text(buffer, n > 0 ? static_cast<size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
    text.pop_back();
  }
  return text.empty() ? "a process that is starting" : text;
}

bool same_file(int fd, const fs::path& path) {
  struct stat open_stat {};
  struct stat path_stat {};
  return fstat(fd, &open_stat) == 0 && stat(path.c_str(), &path_stat) == 0 &&
         open_stat.st_dev == path_stat.st_dev && open_stat.st_ino == path_stat.st_ino;
}

}  // namespace

FileLock::FileLock(fs::path lock_file, const std::string& what, const std::string& holder_kind)
    : file_(std::move(lock_file)) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw core::Error("cannot lock " + what + ": " + file_.string() + ": " +
                        std::strerror(errno));
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = read_holder(fd);
      close(fd);
      if (error == EWOULDBLOCK) {
        throw core::Error(what + " is in use by another " + holder_kind + " (" + holder +
                          "; lock " + file_.string() +
                          "); wait for it to end or choose another output directory");
      }
      throw core::Error("cannot lock " + what + ": " + std::strerror(error));
    }
    if (same_file(fd, file_)) {
      const std::string holder =
          "crossplan pid " + std::to_string(getpid()) + ", started " + utc_now() + "\n";
      if (ftruncate(fd, 0) != 0 ||
          pwrite(fd, holder.data(), holder.size(), 0) != static_cast<ssize_t>(holder.size())) {
        close(fd);
        throw core::Error("cannot lock " + what + ": cannot write lock file " + file_.string());
      }
      fd_ = fd;
      return;
    }
    close(fd);  // the holder removed the file as we opened it: take the new one
  }
  throw core::Error("cannot lock " + what + ": lock file " + file_.string() + " keeps changing");
}

FileLock::~FileLock() {
  unlink(file_.c_str());  // while still holding it: see the constructor's same_file check
  close(fd_);
}

}  // namespace crossplan::sim
