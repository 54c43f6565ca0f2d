// `flapsim view` as a browser meets it, through cpp-httplib's client: the printed URL and token, 403 with an
// empty body without the token, nothing served outside the page, 400 for malformed and oversized requests
// with the session going on, events that drag a slider and restart the run, and a clean stop on SIGTERM.
#include <gtest/gtest.h>

#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/small_flap_case.hpp"

namespace fs = std::filesystem;

namespace {


// `flapsim view CASE --port 0` in a scratch directory, its URL read from its first line of output.
class ViewServer : public ::testing::Test {
 protected:
  ViewServer() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("flapsim-view-server-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "flap.toml") << flapsim::test_support::small_flap_case_toml(2);
    int out[2];
    EXPECT_EQ(pipe(out), 0);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      if (chdir(dir_.c_str()) != 0) _exit(127);
      execl(FLAPSIM_BINARY, FLAPSIM_BINARY, "view", "flap.toml", "--port", "0", "--size", "320x180", "--gl",
            "osmesa", "-o", "saved", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    stdout_ = fdopen(out[0], "r");
    char line[256] = {};
    if (std::fgets(line, sizeof line, stdout_)) url_ = line;
    std::smatch m;
    const std::regex pattern(R"(^http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{32})\n$)");
    if (std::regex_match(url_, m, pattern)) {
      port_ = std::stoi(m[1]);
      token_ = m[2];
    }
  }
  ~ViewServer() override {
    if (pid_ > 0 && !stopped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (stdout_) fclose(stdout_);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(10, 0);
    return c;
  }
  std::string with_token(const std::string& path) const {
    return path + (path.find('?') == std::string::npos ? "?" : "&") + "token=" + token_;
  }
  nlohmann::json status() const {
    auto r = client().Get(with_token("/status").c_str());
    return r && r->status == 200 ? nlohmann::json::parse(r->body) : nlohmann::json();
  }
  // Waits until the session's run of `generation` has finished; false after 30 s.
  bool finished(int generation) const {
    for (int k = 0; k < 300; ++k) {
      const nlohmann::json s = status();
      if (s.contains("run") && s["run"]["generation"] == generation && s["run"]["state"] == "finished") return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }
  int stop() {
    kill(pid_, SIGTERM);
    int raw = 0;
    for (int k = 0; k < 100 && waitpid(pid_, &raw, WNOHANG) == 0; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stopped_ = true;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

  fs::path dir_;
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  std::string url_, token_;
  int port_ = 0;
  bool stopped_ = false;
};

TEST_F(ViewServer, PrintsTheUrlWithA128BitToken) {
  ASSERT_GT(port_, 0) << "printed: " << url_;
  EXPECT_EQ(token_.size(), 32u);
}

TEST_F(ViewServer, EveryRequestNeedsTheToken) {
  ASSERT_GT(port_, 0) << url_;
  for (const std::string path : {"/", "/view.js", "/frame", "/status", "/?token=0123", "/?token="}) {
    auto r = client().Get(path.c_str());
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 403) << path;
    EXPECT_EQ(r->body, "") << path;
  }
  auto post = client().Post("/events?token=x", "[]", "application/json");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 403);
  EXPECT_EQ(post->body, "");
  auto page = client().Get(with_token("/").c_str());
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<img id=\"frame\""), std::string::npos);
  // Only the page's own files: not the case, not the assets directory, not a path out of it.
  for (const std::string path : {"/flap.toml", "/index.html", "/../flap.toml", "/view/view.js", "/%2e%2e/flap.toml"}) {
    auto r = client().Get(with_token(path).c_str());
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
  }
}

TEST_F(ViewServer, BadRequestsGet400AndTheSessionGoesOn) {
  ASSERT_GT(port_, 0) << url_;
  ASSERT_TRUE(finished(1));
  for (const std::string& body : std::vector<std::string>{"[{", "{\"type\":\"move\"}", "[{\"type\":\"move\",\"x\":\"left\",\"y\":1}]",
                                 std::string(100 * 1024, '['), "[{\"type\":\"key\",\"key\":\"" + std::string(40, 'k') + "\",\"down\":true}]"}) {
    auto r = client().Post(with_token("/events").c_str(), body, "application/json");
    ASSERT_TRUE(r) << body.substr(0, 40);
    EXPECT_EQ(r->status, 400) << body.substr(0, 40);
  }
  auto r = client().Get(with_token("/frame?after=x").c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  // Many rapid events: accepted, and the session still answers.
  std::string moves = "[";
  for (int k = 0; k < 1000; ++k) moves += std::string(k ? "," : "") + "{\"type\":\"move\",\"x\":" + std::to_string(k % 300) + ",\"y\":5}";
  moves += "]";
  for (int k = 0; k < 50; ++k) {
    auto m = client().Post(with_token("/events").c_str(), moves, "application/json");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->status, 204);
  }
  EXPECT_EQ(status()["run"]["generation"], 1);
  EXPECT_EQ(stop(), 0);
}

TEST_F(ViewServer, DraggingASliderRestartsTheRunAndChangesTheFrame) {
  ASSERT_GT(port_, 0) << url_;
  ASSERT_TRUE(finished(1));
  auto first = client().Get(with_token("/frame?after=0").c_str());
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200);
  EXPECT_EQ(first->get_header_value("Content-Type"), "image/jpeg");
  const std::string id = first->get_header_value("X-Frame");
  const nlohmann::json speed = status()["layout"]["speed (m/s)"];
  ASSERT_TRUE(speed.is_array()) << status().dump();
  const double x = 0.5 * (speed[0].get<double>() + speed[2].get<double>()), y = 0.5 * (speed[1].get<double>() + speed[3].get<double>());
  const std::string drag = "[{\"type\":\"move\",\"x\":" + std::to_string(x) + ",\"y\":" + std::to_string(y) +
                           "},{\"type\":\"down\",\"x\":" + std::to_string(x) + ",\"y\":" + std::to_string(y) +
                           "},{\"type\":\"move\",\"x\":" + std::to_string(x + 200) + ",\"y\":" + std::to_string(y) +
                           "},{\"type\":\"up\",\"x\":" + std::to_string(x + 200) + ",\"y\":" + std::to_string(y) + "}]";
  auto posted = client().Post(with_token("/events").c_str(), drag, "application/json");
  ASSERT_TRUE(posted);
  EXPECT_EQ(posted->status, 204);
  ASSERT_TRUE(finished(2));
  EXPECT_EQ(status()["settings"]["speed"], 9.0);
  // The latest frame, once the second run's last snapshot is drawn.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto latest = client().Get(with_token("/frame?after=" + id).c_str());
  ASSERT_TRUE(latest);
  ASSERT_EQ(latest->status, 200);
  EXPECT_GT(std::stoi(latest->get_header_value("X-Frame")), std::stoi(id));
  EXPECT_EQ(latest->get_header_value("X-Run").rfind("2:", 0), 0u) << latest->get_header_value("X-Run");
  EXPECT_NE(latest->body, first->body);
  EXPECT_EQ(stop(), 0);
}

}  // namespace
