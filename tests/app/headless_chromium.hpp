// Debian's chromium, headless, driven over the Chrome DevTools Protocol on --remote-debugging-pipe: JSON
// messages separated by NUL, written to its fd 3 and read from its fd 4 (no WebSocket, nothing downloaded).
// Every call has a deadline; whatever goes wrong throws std::runtime_error naming the step. The browser gets a
// fresh profile directory and its own process group; both go when the object does, and the browser also goes
// when the test process is killed.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace flapsim::test_support {

using Timeout = std::chrono::milliseconds;

// What a failed step throws: "browser test, step '<step>': <what>".
std::runtime_error step_failure(const std::string& step, const std::string& what);

// `chromium` on PATH, or nullopt.
std::optional<std::filesystem::path> find_chromium();

class HeadlessChromium {
 public:
  explicit HeadlessChromium(const std::filesystem::path& binary);
  ~HeadlessChromium();  // Browser.close, then SIGKILL to what is left of its process group; the profile goes
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  // Sends `method` (to the page attached as `session`, or to the browser) and returns its result; throws
  // naming `step` on an error answer, a closed pipe or no answer within `timeout`.
  nlohmann::json call(const std::string& step, const std::string& method,
                      const nlohmann::json& params = nlohmann::json::object(), const std::string& session = "",
                      Timeout timeout = std::chrono::seconds(10));
  // The first event `method` of `session` whose params satisfy `match`, received or yet to come.
  nlohmann::json wait_event(const std::string& step, const std::string& method, const std::string& session,
                            const std::function<bool(const nlohmann::json&)>& match, Timeout timeout);

 private:
  // The next message (an answer or an event) before `deadline`; `timeout` is what the message names.
  nlohmann::json read_message(const std::string& step, std::chrono::steady_clock::time_point deadline, Timeout timeout);
  void shut_down();
  std::runtime_error failure(const std::string& step, const std::string& what) const;

  std::filesystem::path dir_;  // profile/ and chromium.log
  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  std::string received_;               // bytes read after the last complete message
  std::deque<nlohmann::json> events_;  // events not yet waited for
  int next_id_ = 1;
};

// One tab, attached with a flat session: evaluate script in it, send it input.
class BrowserPage {
 public:
  // Opens about:blank in a new tab of `browser` and attaches to it.
  explicit BrowserPage(HeadlessChromium& browser);

  const std::string& session() const { return session_; }
  nlohmann::json call(const std::string& step, const std::string& method,
                      const nlohmann::json& params = nlohmann::json::object(),
                      Timeout timeout = std::chrono::seconds(10));
  // The value of a JavaScript expression (promises awaited); throws naming `step` if it threw.
  nlohmann::json evaluate(const std::string& step, const std::string& expression);
  // Evaluates `expression` every 50 ms until it gives something other than null or false; that value.
  nlohmann::json wait_for(const std::string& step, const std::string& expression, Timeout timeout);

 private:
  HeadlessChromium& browser_;
  std::string session_;
};

}  // namespace flapsim::test_support
