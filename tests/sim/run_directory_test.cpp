// The output directory contract (run_directory.hpp): lock, temporary sibling, overwrite.
#include "crossplan/sim/run_directory.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::read_text;

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

std::string error_of(const fs::path& target, bool overwrite) {
  return test_support::thrown_message([&] { RunDirectory dir(target, overwrite); });
}

// An earlier, finished run in `dir`.
void earlier_run(const fs::path& dir) {
  fs::create_directories(dir);
  write(dir / "summary.json", "old summary");
  write(dir / "trajectory.csv", "old rows");
}

TEST(RunDirectory, WritesIntoATemporaryUntilCommitted) {
  const fs::path target = fresh_dir("rundir_fresh") / "out";
  RunDirectory dir(target, false);
  EXPECT_NE(dir.path(), target);
  EXPECT_EQ(dir.path().parent_path(), target.parent_path());
  EXPECT_FALSE(fs::exists(target));
  std::ofstream open_file(dir.path() / "trajectory.csv");
  open_file << "header\n" << std::flush;
  write(dir.path() / "status.json", "running");
  dir.commit();
  EXPECT_EQ(dir.path(), target);
  open_file << "row written after the commit\n" << std::flush;  // the descriptor follows the move
  EXPECT_EQ(read_text(target / "trajectory.csv"), "header\nrow written after the commit\n");
  EXPECT_EQ(read_text(target / "status.json"), "running");
}

TEST(RunDirectory, AnErrorBeforeTheStartLeavesAnEarlierRunIntact) {
  const fs::path target = fresh_dir("rundir_error") / "out";
  earlier_run(target);
  fs::path temporary;
  {
    RunDirectory dir(target, true);
    temporary = dir.path();
    write(dir.path() / "trajectory.csv", "new header only");
    // no commit: the run failed before it started (e.g. SUMO could not load)
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(read_text(target / "summary.json"), "old summary");
  EXPECT_EQ(read_text(target / "trajectory.csv"), "old rows");
}

TEST(RunDirectory, AnEarlierRunIsRefusedWithoutOverwrite) {
  const fs::path target = fresh_dir("rundir_refuse") / "out";
  earlier_run(target);
  const std::string message = error_of(target, false);
  EXPECT_NE(message.find(target.string()), std::string::npos) << message;
  EXPECT_NE(message.find("--overwrite"), std::string::npos) << message;
  EXPECT_EQ(read_text(target / "summary.json"), "old summary");
}

TEST(RunDirectory, OverwriteReplacesTheWholeEarlierRunAtCommit) {
  const fs::path target = fresh_dir("rundir_overwrite") / "out";
  earlier_run(target);
  RunDirectory dir(target, true);
  write(dir.path() / "trajectory.csv", "new rows");
  EXPECT_EQ(read_text(target / "summary.json"), "old summary");  // untouched until the commit
  dir.commit();
  EXPECT_EQ(read_text(target / "trajectory.csv"), "new rows");
  EXPECT_FALSE(fs::exists(target / "summary.json")) << "a mix of two runs";
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(target.parent_path())) {
    ++entries;  // the target and our lock file; no leftover temporaries
  }
  EXPECT_EQ(entries, 2);
}

TEST(RunDirectory, EmptyDirectoryIsFine) {
  const fs::path target = fresh_dir("rundir_empty") / "out";
  fs::create_directories(target);
  RunDirectory dir(target, false);
  write(dir.path() / "status.json", "x");
  dir.commit();
  EXPECT_EQ(read_text(target / "status.json"), "x");
}

TEST(RunDirectory, ForeignFilesAreNeverReplaced) {
  const fs::path parent = fresh_dir("rundir_foreign");
  fs::create_directories(parent / "home");
  write(parent / "home" / "thesis.tex", "precious");
  const std::string message = error_of(parent / "home", true);
  EXPECT_NE(message.find("holds no crossplan run"), std::string::npos) << message;
  EXPECT_EQ(read_text(parent / "home" / "thesis.tex"), "precious");
  write(parent / "file", "a file");
  EXPECT_NE(error_of(parent / "file", true).find("is not a directory"), std::string::npos);
}

TEST(RunDirectory, ASecondRunIsRefusedNamingTheHolder) {
  const fs::path target = fresh_dir("rundir_lock") / "out";
  {
    RunDirectory first(target, false);
    const std::string message = error_of(target, true);
    EXPECT_NE(message.find("in use by another run"), std::string::npos) << message;
    EXPECT_NE(message.find("pid " + std::to_string(::getpid())), std::string::npos) << message;
  }
  RunDirectory after(target, false);  // released with the first
  EXPECT_FALSE(after.committed());
}

TEST(RunDirectory, StaleTemporariesOfKilledRunsAreRemoved) {
  const fs::path parent = fresh_dir("rundir_stale");
  fs::create_directories(parent / ".out.new-999999-0");
  write(parent / ".out.new-999999-0" / "status.json", "killed before it started");
  RunDirectory dir(parent / "out", false);
  EXPECT_FALSE(fs::exists(parent / ".out.new-999999-0"));
}

}  // namespace
}  // namespace crossplan::sim
