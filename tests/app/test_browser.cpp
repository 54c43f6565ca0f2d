// `flapsim view` end to end in headless Chromium (issue 7): the page at the printed URL shows the first run's
// frame, a mouse drag on the speed slider (real input events on the page, at the slider's place in the image
// scaled to the img's box) restarts the run, and a new, different frame arrives; the flow arrow's label is the
// case's speed; a wrong token gets a 403.
// The page's img carries data-frame (the frame's number) and data-run ("generation:state:done/steps"),
// app/view/page/view.js. Needs Debian's chromium (scripts/setup --tests); it fails, never skips, without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/app/headless_chromium.hpp"
#include "tests/app/view_process.hpp"
#include "tests/support/small_flap_case.hpp"

using nlohmann::json;

namespace flapsim::test_support {
namespace {

constexpr auto kRunTimeout = kRunWait;

// The page's frame as {frame, run} once the img shows frame `id` or a later one, fully loaded; null before.
std::string frame_shown(const std::string& id) {
  const std::string shown = "Number(img.dataset.frame) >= " + id + " && img.complete && img.naturalWidth > 0";
  return "(() => { const img = document.getElementById('frame'); return img && " + shown +
         " ? { frame: Number(img.dataset.frame), run: img.dataset.run } : null; })()";
}

// Where the img is on the page (CSS pixels) and how many of them one image pixel is.
struct ImageBox {
  double left = 0, top = 0, width = 0, height = 0, scale_x = 1, scale_y = 1;
  json point(ImagePoint p) const { return {{"x", left + p.x * scale_x}, {"y", top + p.y * scale_y}}; }
  json clip() const { return {{"x", left}, {"y", top}, {"width", width}, {"height", height}, {"scale", 1}}; }
};

ImageBox image_box(BrowserPage& page) {
  const json b = page.evaluate("find the frame on the page",
                               "(() => { const img = document.getElementById('frame'), b = img.getBoundingClientRect();"
                               " return [b.left, b.top, b.width, b.height, img.naturalWidth, img.naturalHeight]; })()");
  const double width = b[2], height = b[3], natural_width = b[4], natural_height = b[5];
  return {b[0], b[1], width, height, width / natural_width, height / natural_height};
}

std::string screenshot(BrowserPage& page, const std::string& step) {
  return page.call(step, "Page.captureScreenshot", {{"format", "png"}, {"clip", image_box(page).clip()}}).at("data");
}

// Presses the left button at `press`, moves to `release` with it held, releases: what a user's drag sends.
void drag(BrowserPage& page, const SliderDrag& d) {
  const ImageBox box = image_box(page);
  const auto mouse = [&](const char* type, ImagePoint at, int buttons) {
    const bool move = type == std::string("mouseMoved");
    json e = box.point(at);
    e["type"] = type;
    e["button"] = move && buttons == 0 ? "none" : "left";
    e["buttons"] = buttons;
    e["clickCount"] = move ? 0 : 1;
    page.call(std::string("drag the speed slider: ") + type, "Input.dispatchMouseEvent", e);
  };
  mouse("mouseMoved", d.press, 0);
  mouse("mousePressed", d.press, 1);
  mouse("mouseMoved", d.release, 1);
  mouse("mouseReleased", d.release, 0);
}

// The number of the session's first frame of a finished run whose /status satisfies `until`: the frame whose
// run label says finished (drawn after the run ended; the session then plays it, so more of the same run
// follow).
std::string settled_frame(const ViewProcess& view, const std::string& step,
                          const std::function<bool(const json&)>& until) {
  const json s = view.wait_status([&](const json& s) { return s["run"]["state"] == "finished" && until(s); });
  if (s.is_null()) {
    const json last = view.status();
    throw step_failure(step, "not within " + std::to_string(kRunWait.count()) + " s; flapsim's /status: run " + last["run"].dump() + ", settings " +
                                 last["settings"].dump());
  }
  const std::string finished = std::to_string(s["run"]["generation"].get<int>()) + ":finished:";
  for (int k = 0; k < 100; ++k) {
    const ViewProcess::Frame f = view.latest_frame();
    if (f.run.rfind(finished, 0) == 0) return std::to_string(f.id);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw step_failure(step, "no frame of the finished run within 10 s (latest: " + view.latest_frame().run + ")");
}

int generation(const json& frame) { return std::stoi(frame["run"].get<std::string>()); }  // "2:finished:..." -> 2

// Chromium found first: without it each test fails with the one line that says what to do.
class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = find_chromium();
    if (!chromium_) GTEST_FAIL() << "chromium is not installed: run scripts/setup --tests";
    view_.emplace();
    ASSERT_GT(view_->port(), 0) << "flapsim view printed: " << view_->url();
  }
  std::string url() const { return view_->url().substr(0, view_->url().find('\n')); }

  std::optional<std::filesystem::path> chromium_;
  std::optional<ViewProcess> view_;
};

TEST_F(Browser, DraggingASliderRestartsTheRunAndChangesTheFrame) {
  HeadlessChromium chromium(*chromium_);
  BrowserPage page(chromium);
  page.call("open the session's URL", "Page.navigate", {{"url", url()}});
  page.wait_for("wait for the first frame", "document.getElementById('frame')?.dataset.frame", kRunTimeout);
  const std::string first_run = settled_frame(*view_, "wait for the first run to finish",
                                              [](const json& s) { return s["run"]["generation"] == 1; });
  const json before = page.wait_for("wait for the first run's last frame", frame_shown(first_run), kRunTimeout);
  EXPECT_EQ(before["run"].get<std::string>().rfind("1:finished:", 0), 0u) << before;
  const std::string before_pixels = screenshot(page, "screenshot the first run's frame");

  const std::optional<SliderDrag> d = view_->speed_drag();
  ASSERT_TRUE(d) << view_->status().dump();
  drag(page, *d);

  // Pressing moves the slider to the press and dragging moves it on, each a change that restarts the run:
  // the last run is the one at the dragged speed.
  const std::string last_run = settled_frame(
      *view_, "wait for the restarted run at the dragged speed",
      [](const json& s) { return s["settings"]["speed"] == kDraggedSpeed && s["run"]["generation"] > 1; });
  const json after = page.wait_for("wait for the restarted run's last frame", frame_shown(last_run), kRunTimeout);
  EXPECT_GT(generation(after), generation(before)) << after;  // the drag restarted the run
  EXPECT_GT(after["frame"].get<int>(), before["frame"].get<int>());
  EXPECT_NE(screenshot(page, "screenshot the restarted run's frame"), before_pixels);
  const std::string status_line =
      page.evaluate("read the status line", "document.getElementById('status').textContent");
  EXPECT_NE(status_line.find("run " + after["run"].get<std::string>()), std::string::npos) << status_line;
  EXPECT_EQ(view_->stop(), 0);
}

// The flow arrow is labelled with the case's speed (issue 14: "U = 1 m/s" whatever the case): a case at
// 4 m/s, a frame of its finished run on the page, and the texts of that frame's 3-D labels in /status.
TEST_F(Browser, TheFlowArrowSaysTheCasesSpeed) {
  std::string at_4_m_s = small_flap_case_toml(2);
  at_4_m_s.replace(at_4_m_s.find("speed = 3.0"), 11, "speed = 4.0");
  view_.reset();
  view_.emplace(at_4_m_s);
  ASSERT_GT(view_->port(), 0) << "flapsim view printed: " << view_->url();
  HeadlessChromium chromium(*chromium_);
  BrowserPage page(chromium);
  page.call("open the session's URL", "Page.navigate", {{"url", url()}});
  const std::string finished = settled_frame(*view_, "wait for the run to finish", [](const json&) { return true; });
  page.wait_for("wait for a frame of the finished run", frame_shown(finished), kRunTimeout);
  const json labels = view_->status()["labels"];
  EXPECT_EQ(std::count(labels.begin(), labels.end(), json("U = 4 m/s")), 1) << labels.dump();
  EXPECT_EQ(view_->stop(), 0);
}

TEST_F(Browser, AWrongTokenGets403AndNoPage) {
  HeadlessChromium chromium(*chromium_);
  BrowserPage page(chromium);
  page.call("watch the tab's network", "Network.enable");
  std::string wrong = url();
  wrong.back() = wrong.back() == '0' ? '1' : '0';
  page.call("open the URL with a wrong token", "Page.navigate", {{"url", wrong}});
  const json response = chromium.wait_event(
      "wait for the answer to the wrong token", "Network.responseReceived", page.session(),
      [](const json& e) { return e.value("type", "") == "Document"; }, std::chrono::seconds(10));
  EXPECT_EQ(response["response"]["status"], 403) << response["response"].dump();
  EXPECT_EQ(page.evaluate("look for the frame", "document.getElementById('frame') === null"), true);
}

}  // namespace
}  // namespace flapsim::test_support
