// `flapsim view` as its tests meet it: the small flap case served on any free port from a scratch directory,
// its URL and token read from the first line it prints, the session's /status, and where a panel's widget is.
// Shared by the HTTP-level tests (test_view_server.cpp) and the browser test (test_browser.cpp).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace httplib {
class Client;
}

namespace flapsim::test_support {

struct ImagePoint {
  double x = 0, y = 0;  // image pixels of the session's frame
};

// The drag the tests make: the speed slider pressed in its middle and released 200 px to the right, past its
// top end, so the speed becomes 3 times the small case's 3 m/s (the slider's range, docs/view.md).
struct SliderDrag {
  ImagePoint press, release;
};
constexpr double kDraggedSpeed = 9.0;  // m/s

// How long a test waits for a session's run: the tiny case runs in about a second on an idle machine, but a
// browser test under a load of 12 on 2 cores once took more than 30 s.
constexpr std::chrono::seconds kRunWait{90};

class ViewProcess {
 public:
  // Starts `flapsim view flap.toml --port 0 --size 320x180 --gl osmesa` with `case_toml` as flap.toml (the
  // small flap case at 3 m/s unless given); waits up to 30 s for its URL.
  explicit ViewProcess(const std::string& case_toml = default_case());
  ~ViewProcess();  // stop(), then the scratch directory goes
  ViewProcess(const ViewProcess&) = delete;
  ViewProcess& operator=(const ViewProcess&) = delete;

  const std::string& url() const { return url_; }  // as printed, with its newline; "" if nothing came
  const std::string& token() const { return token_; }
  int port() const { return port_; }  // 0 if the printed line was not the expected URL

  httplib::Client client() const;  // 10 s read timeout
  std::string with_token(const std::string& path) const;
  nlohmann::json status() const;  // GET /status, or null
  // Waits up to kRunWait for a /status that satisfies `until`; it, or null.
  nlohmann::json wait_status(const std::function<bool(const nlohmann::json&)>& until) const;
  // Waits until the session's run of `generation` has finished; false after kRunWait.
  bool finished(int generation) const;
  // The session's latest frame (GET /frame?after=0): its number (0: none) and run label (X-Run).
  struct Frame {
    std::uint64_t id = 0;
    std::string run;  // "<generation>:<state>:<steps done>/<steps>"
  };
  Frame latest_frame() const;
  // The middle of the panel widget `label` (e.g. "speed (m/s)") from /status's layout.
  std::optional<ImagePoint> widget_centre(const std::string& label) const;
  std::optional<SliderDrag> speed_drag() const;
  // SIGTERM, then SIGKILL after 10 s; the exit status, or -1 when it did not exit by itself.
  int stop();

 private:
  static std::string default_case();

  std::filesystem::path dir_;
  pid_t pid_ = -1;
  int stdout_fd_ = -1;  // its standard output, kept open while it runs
  std::string url_, token_;
  int port_ = 0;
};

}  // namespace flapsim::test_support
