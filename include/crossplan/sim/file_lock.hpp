#pragma once
// An exclusive lock on a resource that one crossplan process at a time may write (a run's output
// directory, a sweep's results file).
//
// Contract: an flock(2) on `lock_file`, taken without waiting and held for the object's life (the
// kernel releases it when the process dies); the file holds the holder's pid and start time,
// which the refusal of a second process names. The destructor removes the file while still
// holding the lock, so a process that opened the old file retries on the new one.

#include <filesystem>
#include <string>

namespace crossplan::sim {

class FileLock {
 public:
  // what: the resource as messages name it ("output directory /x/run"); holder_kind: what holds
  // it ("run", "sweep"). Throws core::Error "<what> is in use by another <holder_kind> (<pid,
  // start>; lock <file>); wait for it to end or ..." when another process holds it, and
  // "cannot lock <what>: ..." when the lock file cannot be created or written.
  FileLock(std::filesystem::path lock_file, const std::string& what,
           const std::string& holder_kind);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

}  // namespace crossplan::sim
