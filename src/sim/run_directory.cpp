#include "crossplan/sim/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <system_error>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

// The files of run_output.hpp; any of them marks a directory as a run.
constexpr const char* kRunFiles[] = {"summary.json", "status.json", "trajectory.csv", "config.ini",
                                     "paths.json"};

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

// Takes the lock file (flock, non-blocking). Returns its descriptor; throws naming the holder.
int take_lock(const fs::path& lock_file, const fs::path& target) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw core::Error("cannot lock output directory " + target.string() + ": " +
                        lock_file.string() + ": " + std::strerror(errno));
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = read_holder(fd);
      close(fd);
      if (error == EWOULDBLOCK) {
        throw core::Error("output directory " + target.string() + " is in use by another run (" +
                          holder + "; lock " + lock_file.string() +
                          "); wait for it to end or choose another output directory");
      }
      throw core::Error("cannot lock output directory " + target.string() + ": " +
                        std::strerror(error));
    }
    if (same_file(fd, lock_file)) {
      const std::string holder =
          "crossplan pid " + std::to_string(getpid()) + ", started " + utc_now() + "\n";
      if (ftruncate(fd, 0) != 0 ||
          pwrite(fd, holder.data(), holder.size(), 0) != static_cast<ssize_t>(holder.size())) {
        close(fd);
        throw core::Error("cannot write lock file " + lock_file.string());
      }
      return fd;
    }
    close(fd);  // the holder removed the file as we opened it: take the new one
  }
  throw core::Error("cannot lock output directory " + target.string() + ": lock file " +
                    lock_file.string() + " keeps changing");
}

bool is_empty_directory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

// Temporaries of earlier runs of this target that were killed before commit (we hold the lock,
// so nobody else writes them).
void remove_stale_temporaries(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0) {
      fs::remove_all(entry.path(), ec);
    }
  }
}

}  // namespace

bool holds_run(const fs::path& dir) {
  std::error_code ec;
  for (const char* file : kRunFiles) {
    if (fs::exists(dir / file, ec)) {
      return true;
    }
  }
  return false;
}

RunDirectory::RunDirectory(fs::path target, bool overwrite)
    : target_(fs::absolute(std::move(target)).lexically_normal()) {
  if (target_.filename().empty()) {
    target_ = target_.parent_path();  // "runs/x/" -> "runs/x"
  }
  const fs::path parent = target_.parent_path();
  const std::string name = target_.filename().string();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) {
    throw core::Error("cannot create output directory " + target_.string() + ": " +
                      (ec ? ec.message() : parent.string() + " is not a directory"));
  }
  lock_file_ = parent / ("." + name + ".lock");
  lock_fd_ = take_lock(lock_file_, target_);
  try {
    const fs::file_status status = fs::symlink_status(target_, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(fs::status(target_, ec))) {
        throw core::Error("output directory " + target_.string() +
                          " exists and is not a directory");
      }
      if (!is_empty_directory(target_)) {
        if (!holds_run(target_)) {
          throw core::Error("output directory " + target_.string() +
                            " is not empty and holds no crossplan run; choose another (crossplan "
                            "never deletes files it did not write)");
        }
        if (!overwrite) {
          throw core::Error("output directory " + target_.string() +
                            " holds an earlier run; pass --overwrite to replace it (only once the "
                            "new run has started), or choose another output directory");
        }
      }
    }
    const std::string prefix = "." + name + ".new-";
    remove_stale_temporaries(parent, prefix);
    static std::atomic<unsigned> counter{0};
    current_ = parent / (prefix + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::create_directory(current_, ec);
    if (ec) {
      throw core::Error("cannot create output directory " + current_.string() + ": " +
                        ec.message());
    }
  } catch (...) {
    unlink(lock_file_.c_str());
    close(lock_fd_);
    throw;
  }
}

RunDirectory::~RunDirectory() {
  std::error_code ec;
  if (!committed_ && !current_.empty()) {
    fs::remove_all(current_, ec);
  }
  unlink(lock_file_.c_str());  // while still holding it: see take_lock's same_file check
  close(lock_fd_);
}

void RunDirectory::commit() {
  if (committed_) {
    return;
  }
  std::error_code ec;
  const bool replace = fs::exists(target_, ec) && !is_empty_directory(target_);
  if (replace) {
    // Swap atomically: readers see the earlier run or the new one, never neither or a mix.
    if (renameat2(AT_FDCWD, current_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      throw core::Error("cannot move the run into " + target_.string() + ": " +
                        std::strerror(errno));
    }
    fs::remove_all(current_, ec);  // now the earlier run
  } else {
    fs::remove(target_, ec);  // an empty directory, or nothing
    fs::rename(current_, target_, ec);
    if (ec) {
      throw core::Error("cannot move the run into " + target_.string() + ": " + ec.message());
    }
  }
  current_ = target_;
  committed_ = true;
}

}  // namespace crossplan::sim
