#include "app/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flapsim::app {
namespace {

constexpr double kRedrawS = 0.1;        // terminal: at most ten drawings a second
constexpr double kFirstLineS = 1.0;     // not a terminal: a task shorter than this says nothing
constexpr double kLineGapS = 1.0;       // and at most one line a second
constexpr double kQuietLineS = 30.0;    // a line at least this often while the task runs
constexpr int kLineFractions = 10;      // and one each time another tenth is done

// The remaining time at the mean step time so far; negative when unknown.
double eta_s(int done, int total, double elapsed_s) {
  return done > 0 && done < total ? elapsed_s * (total - done) / done : -1;
}

}  // namespace

std::string format_duration(double seconds) {
  char buf[32];
  if (seconds < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  } else {
    const long s = std::lround(seconds);
    if (s < 3600)
      std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    else
      std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  }
  return buf;
}

std::string progress_line(int done, int total, double elapsed_s, int bar_width) {
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * bar_width);
  std::string line = "[" + std::string(filled, '#') + std::string(bar_width - filled, '-') + "] ";
  const std::string count = std::to_string(done) + "/" + std::to_string(total);
  const int digits = static_cast<int>(std::to_string(total).size());
  line += std::string(std::max(0, 2 * digits + 1 - static_cast<int>(count.size())), ' ') + count;
  line += "  elapsed " + format_duration(elapsed_s);
  if (const double eta = eta_s(done, total, elapsed_s); eta >= 0) line += "  ETA " + format_duration(eta);
  return line;
}

ProgressText::ProgressText(std::string what, int total, bool terminal)
    : what_(std::move(what)), total_(total), terminal_(terminal) {}

std::string ProgressText::update(int done, double elapsed_s) {
  done_ = done;
  if (finished_) return {};
  const bool drawn_before = last_s_ >= 0;
  if (terminal_) {
    if (drawn_before && elapsed_s - last_s_ < kRedrawS) return {};
  } else {
    if (elapsed_s < kFirstLineS) return {};
    if (drawn_before) {
      if (elapsed_s - last_s_ < kLineGapS) return {};
      const bool tenth = (done - last_done_) * kLineFractions >= total_;
      if (!tenth && elapsed_s - last_s_ < kQuietLineS) return {};
    }
  }
  last_s_ = elapsed_s;
  last_done_ = done;
  drawn_ = true;
  // \r back to the line's start, \033[K clears what a longer previous drawing left.
  if (terminal_) return "\r" + what_ + " " + progress_line(done, total_, elapsed_s) + "\033[K";
  const int percent = total_ > 0 ? static_cast<int>(100.0 * std::clamp(done, 0, total_) / total_) : 100;
  std::string line = "flapsim: " + what_ + ": " + std::to_string(done) + "/" + std::to_string(total_) + " (" +
                     std::to_string(percent) + " %), elapsed " + format_duration(elapsed_s);
  if (const double eta = eta_s(done, total_, elapsed_s); eta >= 0) line += ", ETA " + format_duration(eta);
  return line + "\n";
}

std::string ProgressText::finish(double elapsed_s) {
  if (finished_) return {};
  finished_ = true;
  if (terminal_) return "\r" + what_ + " " + progress_line(done_, total_, elapsed_s) + "\033[K\n";
  if (!drawn_) return {};
  return "flapsim: " + what_ + ": " + std::to_string(done_) + "/" + std::to_string(total_) + " in " +
         format_duration(elapsed_s) + "\n";
}

Progress::Progress(std::string what, int total, bool enabled)
    : text_(std::move(what), total, isatty(STDERR_FILENO) == 1),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::write(const std::string& text) const {
  if (!enabled_ || text.empty()) return;
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

void Progress::update(int done) { write(text_.update(done, elapsed())); }

void Progress::finish() { write(text_.finish(elapsed())); }

}  // namespace flapsim::app
