// Progress on stderr: the bar's text, and when it is written: on a terminal redrawn at most ten times a
// second; otherwise whole lines, none for a task under a second, then at most one a second, at each
// further tenth of the task or every 30 s, and a closing line if any was written.
#include <gtest/gtest.h>

#include "app/progress.hpp"

namespace flapsim::app {
namespace {

TEST(Progress, LineShowsCountsElapsedAndEta) {
  // 25 of 100 steps in 2 s: 75 more at 0.08 s a step = 6 s.
  EXPECT_EQ(progress_line(25, 100, 2.0, 20), "[#####---------------]  25/100  elapsed 2.0 s  ETA 6.0 s");
}

TEST(Progress, DoneLineHasNoEta) {
  EXPECT_EQ(progress_line(100, 100, 65.0, 10), "[##########] 100/100  elapsed 1:05");
}

TEST(Progress, NothingDoneYetHasNoEta) {
  EXPECT_EQ(progress_line(0, 8, 0.04, 4), "[----] 0/8  elapsed 0.0 s");
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(0.84), "0.8 s");
  EXPECT_EQ(format_duration(59.94), "59.9 s");
  EXPECT_EQ(format_duration(125.4), "2:05");
  EXPECT_EQ(format_duration(3725), "1:02:05");
}

TEST(Progress, OnATerminalTheBarIsRedrawnInPlaceTenTimesASecondAtMost) {
  ProgressText text("run tiny", 100, true);
  const std::string first = text.update(1, 0.0);
  EXPECT_EQ(first.rfind("\rrun tiny [", 0), 0u) << first;
  EXPECT_EQ(first.substr(first.size() - 3), "\033[K");  // clears what a longer drawing left
  EXPECT_EQ(text.update(2, 0.05), "");                   // 50 ms later: not yet
  EXPECT_NE(text.update(3, 0.11), "");
  const std::string last = text.finish(0.2);
  EXPECT_EQ(last.back(), '\n');
  EXPECT_NE(last.find(" 3/100"), std::string::npos) << last;
  EXPECT_EQ(text.finish(0.3), "");  // once
}

TEST(Progress, OtherwiseAShortTaskSaysNothing) {
  ProgressText text("run tiny", 10, false);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(text.update(k, 0.09 * k), "") << k;
  EXPECT_EQ(text.finish(0.95), "");
}

TEST(Progress, OtherwiseWholeLinesAtEachTenthAtMostOneASecond) {
  ProgressText text("frames", 1000, false);
  // 10 frames a second: the first line once a second has passed, then one per 100 frames (10 s).
  std::vector<std::string> lines;
  for (int k = 1; k <= 1000; ++k)
    if (std::string t = text.update(k, 0.1 * k); !t.empty()) lines.push_back(t);
  lines.push_back(text.finish(100.05));
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines[0], "flapsim: frames: 10/1000 (1 %), elapsed 1.0 s, ETA 1:39\n");
  EXPECT_EQ(lines[1], "flapsim: frames: 110/1000 (11 %), elapsed 11.0 s, ETA 1:29\n");
  EXPECT_EQ(lines[9], "flapsim: frames: 910/1000 (91 %), elapsed 1:31, ETA 9.0 s\n");
  EXPECT_EQ(lines[10], "flapsim: frames: 1000/1000 in 1:40\n");
  for (const std::string& line : lines) EXPECT_EQ(line.find('\r'), std::string::npos) << line;
}

TEST(Progress, OtherwiseASlowTaskStillSpeaksEveryThirtySeconds) {
  ProgressText text("run big", 10000, false);
  int lines = 0;
  for (int k = 1; k <= 100; ++k) lines += !text.update(k, 1.0 * k).empty();  // a step a second: 1 % in 100 s
  EXPECT_EQ(lines, 4);  // at 1 s, 31 s, 61 s and 91 s
}

}  // namespace
}  // namespace flapsim::app
