// `flapsim view` as a browser meets it, through cpp-httplib's client: the printed URL and token, 403 with an
// empty body without the token, nothing served outside the page, 400 for malformed and oversized requests
// with the session going on, events that drag a slider and restart the run, and a clean stop on SIGTERM.
#include <gtest/gtest.h>

#include <httplib.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/app/view_process.hpp"

namespace {

using flapsim::test_support::ViewProcess;

class ViewServer : public ::testing::Test, protected ViewProcess {};

TEST_F(ViewServer, PrintsTheUrlWithA128BitToken) {
  ASSERT_GT(port(), 0) << "printed: " << url();
  EXPECT_EQ(token().size(), 32u);
}

TEST_F(ViewServer, EveryRequestNeedsTheToken) {
  ASSERT_GT(port(), 0) << url();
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
  ASSERT_GT(port(), 0) << url();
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
  ASSERT_GT(port(), 0) << url();
  ASSERT_TRUE(finished(1));
  auto first = client().Get(with_token("/frame?after=0").c_str());
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200);
  EXPECT_EQ(first->get_header_value("Content-Type"), "image/jpeg");
  const std::string id = first->get_header_value("X-Frame");
  const auto drag = speed_drag();
  ASSERT_TRUE(drag) << status().dump();
  const auto event = [](const char* type, flapsim::test_support::ImagePoint p) {
    return nlohmann::json{{"type", type}, {"x", p.x}, {"y", p.y}};
  };
  const nlohmann::json events = {event("move", drag->press), event("down", drag->press), event("move", drag->release),
                                 event("up", drag->release)};
  auto posted = client().Post(with_token("/events").c_str(), events.dump(), "application/json");
  ASSERT_TRUE(posted);
  EXPECT_EQ(posted->status, 204);
  ASSERT_TRUE(finished(2));
  EXPECT_EQ(status()["settings"]["speed"], flapsim::test_support::kDraggedSpeed);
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
