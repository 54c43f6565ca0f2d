// StagedOutput: files appear in the target only on commit; a staging directory that a killed process left
// for the same target is found by its marker and removed, with a note, while another target's, or a live
// process's, stays.
#include "core/io/staged_output.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/core/test_case_files.hpp"

namespace fs = std::filesystem;

namespace flapsim {
namespace {

// The staging directories in `dir`.
std::vector<fs::path> staging_dirs(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(".flapsim-staging-", 0) == 0) found.push_back(e.path());
  return found;
}

// A process id that no longer runs: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

// A staging directory as a process `pid` killed outright would leave it, for `target`.
fs::path left_behind(const fs::path& parent, const std::string& name, long pid, const fs::path& target) {
  const fs::path dir = parent / (".flapsim-staging-" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "forces.csv") << "step,t\n0,0\n";
  std::ofstream(dir / kStagingMarker) << pid << "\n" << fs::absolute(target).lexically_normal().string() << "\n";
  return dir;
}

TEST(StagedOutput, FilesAppearOnlyOnCommit) {
  testing::ScratchDir scratch;
  const fs::path target = scratch.path() / "run";
  {
    StagedOutput out(target);
    std::ofstream(out.file("a.csv")) << "x\n";
    EXPECT_FALSE(fs::exists(target));
    ASSERT_EQ(staging_dirs(scratch.path()).size(), 1u);
    EXPECT_TRUE(fs::exists(staging_dirs(scratch.path())[0] / kStagingMarker));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(target / "a.csv"));
  EXPECT_FALSE(fs::exists(target / kStagingMarker));  // the marker stays out of the results
  EXPECT_TRUE(staging_dirs(scratch.path()).empty());
  { StagedOutput uncommitted(target); }
  EXPECT_TRUE(staging_dirs(scratch.path()).empty());
}

TEST(StagedOutput, RemovesWhatAKilledRunLeftForTheSameTargetAndSaysSo) {
  testing::ScratchDir scratch;
  const fs::path target = scratch.path() / "run";
  const pid_t gone = dead_pid();
  const fs::path stale = left_behind(scratch.path(), "1", gone, target);
  const fs::path other_target = left_behind(scratch.path(), "2", gone, scratch.path() / "other");
  const fs::path live = left_behind(scratch.path(), "3", getpid(), target);
  std::vector<std::string> notes;
  {
    StagedOutput out(target, [&](const std::string& note) { notes.push_back(note); });
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other_target));
  EXPECT_TRUE(fs::exists(live));  // a run still going into the same target
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "removed " + stale.string() + ", left by an earlier run into " + target.string() +
                          " that was killed before it finished (process " + std::to_string(gone) + ")");
}

}  // namespace
}  // namespace flapsim
