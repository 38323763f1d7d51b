#pragma once
// The output directory of one run (README § Outputs, overwriting, signals and exit codes).
//
// Contract:
//   - The target is locked for the whole run: `<parent>/.<name>.lock`, an flock(2) held by this
//     process (released by the kernel if it dies) and holding its pid and start time. A second
//     run with the same target is refused with a message naming the holder.
//   - A target that already holds a run (any of the files of run_output.hpp) is refused unless
//     `overwrite`; a target holding anything else is always refused (never deleted); a missing
//     or empty target directory is fine.
//   - The run is written into a fresh temporary sibling `<parent>/.<name>.new-<pid>-<n>` and moved
//     to the target by commit(), once it has started. An error before that removes the temporary
//     and leaves the target (an earlier run included) exactly as it was; with `overwrite`, the
//     earlier run is replaced by commit() only. Files opened in path() stay valid across commit()
//     (a rename keeps open descriptors).

#include <filesystem>
#include <memory>
#include <string>

#include "crossplan/sim/file_lock.hpp"

namespace crossplan::sim {

class RunDirectory {
 public:
  // Locks and checks `target`, creates the temporary. Throws core::Error naming the target (and
  // the lock holder) when it is in use, holds an earlier run and !overwrite, holds other files,
  // is not a directory, or cannot be created.
  RunDirectory(std::filesystem::path target, bool overwrite);
  // Removes the temporary unless committed; releases the lock.
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // Where the run's files go now: the temporary before commit(), the target after.
  const std::filesystem::path& path() const { return current_; }
  const std::filesystem::path& target() const { return target_; }
  bool committed() const { return committed_; }

  // Moves the run to the target (replacing an earlier run there). Idempotent. Throws core::Error.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path current_;
  std::unique_ptr<FileLock> lock_;  // released after the destructor has removed the temporary
  bool committed_ = false;
};

// True when `dir` holds any of the files a run writes (run_output.hpp).
bool holds_run(const std::filesystem::path& dir);

}  // namespace crossplan::sim
