#include "tests/app/view_process.hpp"

#include <httplib.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <thread>

#include "tests/support/small_flap_case.hpp"

namespace fs = std::filesystem;

namespace flapsim::test_support {
namespace {

// One line from `fd`, up to its newline, or what came before `timeout` ran out or the writer closed.
std::string read_line(int fd, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string line;
  char c = 0;
  while (line.empty() || line.back() != '\n') {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0 || read(fd, &c, 1) != 1) break;
    line += c;
  }
  return line;
}

// Waits up to `timeout` for `pid` to exit; its status, or nullopt while it still runs.
std::optional<int> wait_exit(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int raw = 0;
    if (waitpid(pid, &raw, WNOHANG) == pid) return raw;
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

std::string ViewProcess::default_case() { return small_flap_case_toml(2); }

ViewProcess::ViewProcess(const std::string& case_toml) {
  std::random_device rd;
  dir_ = fs::temp_directory_path() / ("flapsim-view-server-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir_);
  std::ofstream(dir_ / "flap.toml") << case_toml;
  int out[2];
  if (pipe(out) != 0) return;
  pid_ = fork();
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // stops cleanly if the test is killed
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    if (chdir(dir_.c_str()) != 0) _exit(127);
    execl(FLAPSIM_BINARY, FLAPSIM_BINARY, "view", "flap.toml", "--port", "0", "--size", "320x180", "--gl", "osmesa",
          "-o", "saved", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  stdout_fd_ = out[0];
  url_ = read_line(stdout_fd_, std::chrono::seconds(30));
  std::smatch m;
  const std::regex pattern(R"(^http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{32})\n$)");
  if (std::regex_match(url_, m, pattern)) {
    port_ = std::stoi(m[1]);
    token_ = m[2];
  }
}

ViewProcess::~ViewProcess() {
  stop();
  if (stdout_fd_ >= 0) close(stdout_fd_);
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

httplib::Client ViewProcess::client() const {
  httplib::Client c("127.0.0.1", port_);
  c.set_read_timeout(10, 0);
  return c;
}

std::string ViewProcess::with_token(const std::string& path) const {
  return path + (path.find('?') == std::string::npos ? "?" : "&") + "token=" + token_;
}

nlohmann::json ViewProcess::status() const {
  auto r = client().Get(with_token("/status").c_str());
  return r && r->status == 200 ? nlohmann::json::parse(r->body) : nlohmann::json();
}

nlohmann::json ViewProcess::wait_status(const std::function<bool(const nlohmann::json&)>& until) const {
  const auto deadline = std::chrono::steady_clock::now() + kRunWait;
  while (std::chrono::steady_clock::now() < deadline) {
    const nlohmann::json s = status();
    if (s.contains("run") && until(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return nullptr;
}

bool ViewProcess::finished(int generation) const {
  return !wait_status([&](const nlohmann::json& s) {
            return s["run"]["generation"] == generation && s["run"]["state"] == "finished";
          }).is_null();
}

ViewProcess::Frame ViewProcess::latest_frame() const {
  auto r = client().Get(with_token("/frame?after=0").c_str());
  if (!r || r->status != 200) return {};
  return {std::stoull(r->get_header_value("X-Frame")), r->get_header_value("X-Run")};
}

std::optional<ImagePoint> ViewProcess::widget_centre(const std::string& label) const {
  const nlohmann::json layout = status()["layout"];
  if (!layout.contains(label) || !layout[label].is_array() || layout[label].size() != 4) return std::nullopt;
  const nlohmann::json& r = layout[label];  // [x0, y0, x1, y1]
  return ImagePoint{0.5 * (r[0].get<double>() + r[2].get<double>()), 0.5 * (r[1].get<double>() + r[3].get<double>())};
}

std::optional<SliderDrag> ViewProcess::speed_drag() const {
  const std::optional<ImagePoint> centre = widget_centre("speed (m/s)");
  if (!centre) return std::nullopt;
  return SliderDrag{*centre, {centre->x + 200.0, centre->y}};
}

int ViewProcess::stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  std::optional<int> raw = wait_exit(pid_, std::chrono::seconds(10));
  if (!raw) {
    kill(pid_, SIGKILL);
    raw = wait_exit(pid_, std::chrono::seconds(10));
  }
  pid_ = -1;
  return raw && WIFEXITED(*raw) && !WIFSIGNALED(*raw) ? WEXITSTATUS(*raw) : -1;
}

}  // namespace flapsim::test_support
