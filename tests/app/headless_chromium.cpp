#include "tests/app/headless_chromium.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace flapsim::test_support {
namespace {

std::string seconds(Timeout t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", t.count() / 1000.0);
  return text;
}

// Headless, no sandbox (root in a container), no GPU, no proxy, and no background traffic at start (a
// closed network refuses those connections, and a test must not wait on them).
std::vector<std::string> chromium_arguments(const fs::path& binary, const fs::path& profile) {
  return {binary.string(),
          "--headless",
          "--no-sandbox",
          "--disable-gpu",
          "--disable-quic",
          "--no-first-run",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--no-proxy-server",
          "--window-size=800,600",
          "--remote-debugging-pipe",
          "--user-data-dir=" + profile.string()};
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

std::runtime_error step_failure(const std::string& step, const std::string& what) {
  return std::runtime_error("browser test, step '" + step + "': " + what);
}

std::optional<fs::path> find_chromium() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t begin = 0; begin <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(begin, end - begin)) / "chromium";
    if (end > begin && access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return std::nullopt;
}

HeadlessChromium::HeadlessChromium(const fs::path& binary) {
  std::random_device rd;
  dir_ = fs::temp_directory_path() / ("flapsim-chromium-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir_ / "profile");
  const std::vector<std::string> args = chromium_arguments(binary, dir_ / "profile");
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int commands[2], answers[2];  // [read end, write end]
  if (pipe2(commands, O_CLOEXEC) != 0 || pipe2(answers, O_CLOEXEC) != 0) {
    shut_down();
    throw step_failure("start chromium", "no pipe");
  }
  const int log = open((dir_ / "chromium.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null = open("/dev/null", O_RDONLY | O_CLOEXEC);
  signal(SIGPIPE, SIG_IGN);  // a browser gone shows as a failed write, not a dead test
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);                     // its own group: its helpers go with it
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // and it goes if the test is killed
    // Above 10 first, so that moving them to 3 and 4 cannot overwrite one with the other.
    const int read_commands = fcntl(commands[0], F_DUPFD_CLOEXEC, 10);
    const int write_answers = fcntl(answers[1], F_DUPFD_CLOEXEC, 10);
    dup2(null, STDIN_FILENO);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    dup2(read_commands, 3);
    dup2(write_answers, 4);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (pid_ > 0) setpgid(pid_, pid_);  // as the child does: a kill of the group cannot come before it exists
  close(commands[0]);
  close(answers[1]);
  close(log);
  close(null);
  to_browser_ = commands[1];
  from_browser_ = answers[0];
  try {
    if (pid_ < 0) throw step_failure("start chromium", "fork failed");
    call("start chromium", "Browser.getVersion", json::object(), "", std::chrono::seconds(30));
  } catch (...) {
    shut_down();
    throw;
  }
}

HeadlessChromium::~HeadlessChromium() { shut_down(); }

void HeadlessChromium::shut_down() {
  if (pid_ > 0) {
    try {
      call("close chromium", "Browser.close", json::object(), "", std::chrono::seconds(3));
    } catch (const std::runtime_error&) {  // gone already, or not answering: killed below
    }
    close(to_browser_);
    // Waits (up to 5 s) without reaping, so the group's id stays ours until it is killed.
    siginfo_t info{};
    for (int k = 0; k < 100; ++k) {
      info.si_pid = 0;
      if (waitid(P_PID, pid_, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (from_browser_ >= 0) close(from_browser_);
  from_browser_ = to_browser_ = -1;
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::runtime_error HeadlessChromium::failure(const std::string& step, const std::string& what) const {
  const std::string log = last_line(dir_ / "chromium.log");
  return step_failure(step, what + (log.empty() ? "" : " (chromium's log ends: " + log + ")"));
}

json HeadlessChromium::read_message(const std::string& step, Clock::time_point deadline, Timeout timeout) {
  for (;;) {
    const std::size_t end = received_.find('\0');
    if (end != std::string::npos) {
      json message = json::parse(received_.substr(0, end), nullptr, false);
      received_.erase(0, end + 1);
      if (message.is_discarded()) throw failure(step, "chromium sent a message that is not JSON");
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{from_browser_, POLLIN, 0};
    const int ready = left > 0 ? poll(&p, 1, static_cast<int>(left)) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) throw failure(step, "no answer from chromium within " + seconds(timeout));
    char buffer[65536];
    const ssize_t n = read(from_browser_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw failure(step, "chromium closed its pipe");
    received_.append(buffer, static_cast<std::size_t>(n));
  }
}

json HeadlessChromium::call(const std::string& step, const std::string& method, const json& params,
                            const std::string& session, Timeout timeout) {
  const auto deadline = Clock::now() + timeout;
  const int id = next_id_++;
  json message = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) message["sessionId"] = session;
  const std::string bytes = message.dump() + '\0';
  for (std::size_t sent = 0; sent < bytes.size();) {
    const ssize_t n = write(to_browser_, bytes.data() + sent, bytes.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw failure(step, "chromium's pipe is closed (" + method + ")");
    sent += static_cast<std::size_t>(n);
  }
  for (;;) {
    json answer = read_message(step, deadline, timeout);
    if (answer.contains("method")) {
      events_.push_back(std::move(answer));
    } else if (answer.value("id", 0) == id) {
      if (answer.contains("error")) throw failure(step, method + " failed: " + answer["error"].dump());
      return answer.value("result", json::object());
    }  // else the answer to an earlier call that ran out of time
  }
}

json HeadlessChromium::wait_event(const std::string& step, const std::string& method, const std::string& session,
                                  const std::function<bool(const json&)>& match, Timeout timeout) {
  const auto wanted = [&](const json& e) {
    return e.value("method", "") == method && e.value("sessionId", "") == session &&
           match(e.value("params", json::object()));
  };
  for (auto it = events_.begin(); it != events_.end(); ++it)
    if (wanted(*it)) {
      json params = (*it)["params"];
      events_.erase(it);
      return params;
    }
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    json message = read_message(step, deadline, timeout);
    if (!message.contains("method")) continue;
    if (wanted(message)) return message["params"];
    events_.push_back(std::move(message));
  }
}

BrowserPage::BrowserPage(HeadlessChromium& browser) : browser_(browser) {
  const json target = browser_.call("open a tab", "Target.createTarget", {{"url", "about:blank"}});
  session_ =
      browser_
          .call("attach to the tab", "Target.attachToTarget", {{"targetId", target.at("targetId")}, {"flatten", true}})
          .at("sessionId");
}

json BrowserPage::call(const std::string& step, const std::string& method, const json& params, Timeout timeout) {
  return browser_.call(step, method, params, session_, timeout);
}

json BrowserPage::evaluate(const std::string& step, const std::string& expression) {
  const json r =
      call(step, "Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
  if (r.contains("exceptionDetails"))
    throw step_failure(step, "the page's script threw: " + r["exceptionDetails"].dump());
  return r.at("result").value("value", json());
}

json BrowserPage::wait_for(const std::string& step, const std::string& expression, Timeout timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    json value = evaluate(step, expression);
    if (!value.is_null() && value != false) return value;
    if (Clock::now() > deadline) throw step_failure(step, "not within " + seconds(timeout) + ": " + expression);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace flapsim::test_support
