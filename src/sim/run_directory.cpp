#include "crossplan/sim/run_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

// The files of run_output.hpp; any of them marks a directory as a run.
constexpr const char* kRunFiles[] = {"summary.json", "status.json", "trajectory.csv", "config.ini",
                                     "paths.json"};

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
  lock_ = std::make_unique<FileLock>(parent / ("." + name + ".lock"),
                                     "output directory " + target_.string(), "run");
  {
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
  }
}

RunDirectory::~RunDirectory() {
  std::error_code ec;
  if (!committed_ && !current_.empty()) {
    fs::remove_all(current_, ec);
  }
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
