// Progress of a long task on stderr. On a terminal a bar redrawn in place at most ten times a second:
// "run tiny [########------]  73/149  elapsed 1.2 s  ETA 1.3 s". Otherwise (a log, a pipe, a test) whole
// lines, only for a task that has run a second, and then at most one a second: each time another tenth
// of the task is done or 30 s have passed, and a closing line when it ends:
// "flapsim: run tiny: 73/149 (49 %), elapsed 1.2 s, ETA 1.3 s". Nothing when the user asked for quiet.
#pragma once

#include <chrono>
#include <string>

namespace flapsim::app {

// What to write when, without a clock or a stream: Progress's policy, tested on its own.
class ProgressText {
 public:
  ProgressText(std::string what, int total, bool terminal);
  // The text to write after `done` of the steps at `elapsed_s` since the start; "" for nothing now.
  std::string update(int done, double elapsed_s);
  // The closing text (once; "" after the first call, or when nothing needs closing).
  std::string finish(double elapsed_s);

 private:
  std::string what_;
  int total_;
  bool terminal_;
  int done_ = 0;
  bool drawn_ = false, finished_ = false;
  double last_s_ = -1;   // when the last text was made; -1: never
  int last_done_ = 0;    // the steps it showed
};

class Progress {
 public:
  // `what` names the task ("run tiny", "frames"); writes only if `enabled`.
  Progress(std::string what, int total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(int done);
  void finish();  // once; also on destruction

 private:
  double elapsed() const;
  void write(const std::string& text) const;

  ProgressText text_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

// The bar's text for `done` of `total` steps after `elapsed_s` seconds; the ETA extrapolates the mean
// step time. `bar_width` characters between the brackets.
std::string progress_line(int done, int total, double elapsed_s, int bar_width = 30);

// "0.8 s", "12.3 s", "2:05", "1:02:05".
std::string format_duration(double seconds);

}  // namespace flapsim::app
