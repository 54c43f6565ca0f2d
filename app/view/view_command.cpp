// `flapsim view`: the session served over HTTP to a browser, a demo script replayed into frames, and the
// latency benchmark through the same server.
#include "app/view/view_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <thread>

#include "app/commands.hpp"
#include "app/figure.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "app/view/view_script.hpp"
#include "app/view/view_server.hpp"
#include "app/view/view_session.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/shipped_data.hpp"
#include "core/io/staged_output.hpp"
#include "render/image_codec.hpp"
#include "render/video_sink.hpp"

#include <httplib.h>  // after Eigen: it brings <resolv.h>, whose _res macro breaks Eigen's headers

namespace flapsim::view {
namespace {

constexpr int kJpegQuality = 85;
constexpr std::size_t kEventQueueCapacity = 4096;
constexpr auto kFrameInterval = std::chrono::milliseconds(33);  // at most ~30 frames a second when animating

std::string video_name(const std::filesystem::path& script) { return script.stem().string() + ".mp4"; }

// The options checked; the output directory is `output_dir` (-o, or the default of what is shown).
ViewOptions view_options(const ViewRequest& r, std::filesystem::path output_dir) {
  const app::Dimensions size = app::parse_image_size(r.size);
  ViewOptions o;
  o.width = size.first;
  o.height = size.second;
  o.backend = render::parse_gl_backend(r.gl, "--gl");
  o.output_dir = std::move(output_dir);
  return o;
}

std::string run_label(const RunProgress& p) {
  return std::to_string(p.generation) + ":" + state_name(p.state) + ":" + std::to_string(p.steps_done) + "/" +
         std::to_string(p.steps);
}

// The panels' widgets as {label: [x0, y0, x1, y1]} in image pixels: what a test script needs to aim at one.
nlohmann::json layout_json(const Layout& layout) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [label, r] : layout) out[label] = {r.x0, r.y0, r.x1, r.y1};
  return out;
}

nlohmann::json status_json(const ViewSession& session) {
  const RunProgress p = session.runs().progress();
  return {{"run", {{"generation", p.generation}, {"state", state_name(p.state)}, {"steps_done", p.steps_done},
                   {"steps", p.steps}, {"message", p.message}}},
          {"settings", settings_of(session.state())},
          {"recording", session.recording()},
          {"layout", layout_json(session.layout())},
          {"labels", session.scene_labels()},
          {"message", session.message()}};
}

// The session's loop, on the thread that owns the GL context: take the events, draw, publish, until
// `stopping` or a signal (`stop`). Idle (no events, nothing animating, the latest frame showing the run as
// it is) it waits for events rather than drawing; a run that ends just after a frame still gets the frame
// (and status) that says so.
void session_loop(ViewSession& session, EventQueue& events, FrameExchange& frames, std::mutex& status_mutex,
                  std::string& status, const std::atomic<bool>& stopping, const StopRequest& stop) {
  auto last = std::chrono::steady_clock::now();
  bool first = true;
  std::string shown_run;  // the run as the latest frame shows it
  while (!stopping && !stop.requested()) {
    const std::string run = run_label(session.runs().progress());  // before drawing: the frame is at least this new
    const bool animating = session.animating() || run != shown_run;
    std::vector<InputEvent> batch = events.take(animating ? std::chrono::milliseconds(0) : std::chrono::milliseconds(200));
    if (stopping || stop.requested()) break;
    if (batch.empty() && !animating && !first) continue;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::min(std::chrono::duration<double>(now - last).count(), 0.1);
    last = now;
    const render::Image image = session.frame(batch, first ? 0.0 : wall);
    first = false;
    const std::vector<std::uint8_t> jpeg = render::encode_jpeg(image, kJpegQuality);
    frames.publish(std::string(jpeg.begin(), jpeg.end()), run);
    shown_run = run;
    {
      std::lock_guard lock(status_mutex);
      status = status_json(session).dump();
    }
    if (session.animating() && batch.empty()) std::this_thread::sleep_until(now + kFrameInterval);
  }
}

CaseSpec load_view_case(const ViewRequest& r, const std::optional<std::filesystem::path>& script_case) {
  if (!r.case_file.empty()) return load_case(r.case_file);
  if (script_case) return load_case(*script_case);
  return load_case(asset_path("cases/manduca_forced.toml"));
}

// Serves until SIGINT or SIGTERM, or until `driver` (given the port and token, on its own thread) returns.
// A signal is how a session ends: the loop sees the StopRequest and stops the server (exit 0).
int serve(const ViewRequest& r, std::function<void(int port, const std::string& token)> driver = {}) {
  CaseSpec spec = load_view_case(r, std::nullopt);
  ViewOptions options = view_options(r, app::output_dir(r.output_dir, spec.name, spec.file.string()));
  options.play_when_run_finishes = !driver;  // a user's session; the latency benchmark times an idle one
  const StopRequest stop;
  EventQueue events(kEventQueueCapacity);
  FrameExchange frames;
  std::mutex status_mutex;
  std::string status = "{}";
  std::atomic<bool> stopping = false;
  const std::string token = random_token();
  ViewServer server(r.host, r.port, token, events, frames, [&] {
    std::lock_guard lock(status_mutex);
    return status;
  });

  std::exception_ptr failure;
  std::promise<void> session_ready;
  std::thread session_thread([&] {
    try {
      ViewSession session(std::move(spec), options);
      std::fprintf(stderr, "flapsim: OpenGL %s\n", session.gl_description().c_str());
      session_ready.set_value();
      session_loop(session, events, frames, status_mutex, status, stopping, stop);
      session.end_recording(true);  // a sequence being saved keeps the frames written so far
    } catch (...) {
      failure = std::current_exception();
      try {
        session_ready.set_value();
      } catch (const std::future_error&) {  // already set: the failure came later
      }
    }
    stopping = true;
    frames.close();  // no frame comes after this: wake the requests waiting for one
    server.stop();
  });
  session_ready.get_future().wait();
  if (!failure) {
    std::printf("%s\n", server.url().c_str());
    std::fflush(stdout);
  }
  std::thread driver_thread;
  if (!failure && driver)
    driver_thread = std::thread([&] {
      driver(server.port(), token);
      server.stop();
    });
  if (!failure) server.listen();
  if (driver_thread.joinable()) driver_thread.join();
  stopping = true;
  events.notify();
  session_thread.join();
  if (failure) std::rethrow_exception(failure);
  return app::kExitOk;
}

// The demo's frames: the PNG sequence and, with --video, the MP4 at the script's fps.
std::vector<std::unique_ptr<render::FrameSink>> demo_sinks(const StagedOutput& out, const ViewRequest& r,
                                                           const DemoScript& script, const ViewOptions& options) {
  std::vector<std::unique_ptr<render::FrameSink>> sinks;
  sinks.push_back(std::make_unique<render::PngSequenceSink>(out.file("frames")));
  if (r.video)
    sinks.push_back(std::make_unique<render::VideoSink>(out.file(video_name(r.script)), options.width, options.height,
                                                        static_cast<int>(script.fps)));
  return sinks;
}

// Ctrl-C stops between frames (Interrupted): the staged frames and a partial video are removed.
int replay(const ViewRequest& r) {
  const DemoScript script = load_demo_script(r.script);
  const std::filesystem::path dir = app::output_dir(r.output_dir, r.script.stem().string(), r.script.string());
  const ViewOptions options = view_options(r, dir);
  if (r.video) {
    if (script.fps != std::round(script.fps) || script.fps > 240)
      throw InputError(r.script.string(), 0, "fps: a video needs a whole number of frames per second in 1 .. 240");
    if (options.width % 2 != 0 || options.height % 2 != 0)
      throw InputError("--size: a video needs an even width and height (4:2:0 chroma), got " + r.size);
  }
  StagedOutput out(dir, app::print_note);
  const StopRequest stop;
  {
    ViewSession session(load_view_case(r, script.case_file), options);
    std::fprintf(stderr, "flapsim: OpenGL %s\n", session.gl_description().c_str());
    auto sinks = demo_sinks(out, r, script, options);
    std::size_t next = 0;
    const int n = script.frame_count();
    app::Progress progress("frames", n, !r.quiet);
    for (int k = 0; k < n; ++k) {
      stop.throw_if_requested();
      const double t = k / script.fps;
      for (; next < script.actions.size() && script.actions[next].at_s <= t + 1e-9; ++next) {
        const DemoAction& a = script.actions[next];
        session.apply(a.set, a.where);
        if (a.caption) session.set_caption(*a.caption);
      }
      session.settle();
      const render::Image frame = session.frame({}, k == 0 ? 0.0 : 1.0 / script.fps);
      for (auto& sink : sinks) sink->add(frame, t);
      progress.update(k + 1);
    }
    progress.finish();
    for (auto& sink : sinks) sink->finish();
  }
  out.commit();
  std::printf("%s\n", (dir / "frames").string().c_str());
  if (r.video) std::printf("%s\n", (dir / video_name(r.script)).string().c_str());
  return app::kExitOk;
}

// Times `count` wheel events over the 3-D view, each from its POST to the arrival of the frame drawn after it,
// through the HTTP server as the page does it, with no run computing. Prints the median and extremes.
int bench_latency(const ViewRequest& r) {
  std::vector<double> ms;
  const int status = serve(r, [&](int port, const std::string& token) {
    httplib::Client client(r.host, port);
    client.set_read_timeout(30, 0);
    const std::string q = "token=" + token;
    auto idle = [&] {
      auto s = client.Get(("/status?" + q).c_str());
      if (!s) return false;
      const auto j = nlohmann::json::parse(s->body, nullptr, false);
      return j.is_object() && j.contains("run") && j["run"]["state"] != "running";
    };
    while (!idle()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    auto latest = client.Get(("/frame?after=0&" + q).c_str());
    std::uint64_t id = latest ? std::stoull("0" + latest->get_header_value("X-Frame")) : 0;
    const app::Dimensions size = app::parse_dimensions(r.size, "--size", "WIDTHxHEIGHT");
    const std::string at = ",\"x\":" + std::to_string(0.65 * size.first) + ",\"y\":" + std::to_string(0.5 * size.second);
    for (int k = 0; k < r.bench_latency; ++k) {
      const std::string event = "[{\"type\":\"wheel\",\"dy\":" + std::string(k % 2 ? "-1" : "1") + at + "}]";
      const auto t0 = std::chrono::steady_clock::now();
      client.Post(("/events?" + q).c_str(), event, "application/json");
      auto frame = client.Get(("/frame?after=" + std::to_string(id) + "&" + q).c_str());
      const auto t1 = std::chrono::steady_clock::now();
      if (!frame || frame->status != 200) continue;
      id = std::stoull("0" + frame->get_header_value("X-Frame"));
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
  });
  if (ms.empty()) throw std::runtime_error("--bench-latency: no frame came back");
  std::sort(ms.begin(), ms.end());
  std::printf("input event to updated frame, %s, %zu events: median %.1f ms, min %.1f ms, max %.1f ms\n",
              r.size.c_str(), ms.size(), ms[ms.size() / 2], ms.front(), ms.back());
  return status;
}

}  // namespace

int run_view(const ViewRequest& r) {
  if (r.video && r.script.empty()) throw InputError("--video: only with --script (the session saves videos from its panel)");
  try {
    if (!r.script.empty()) return replay(r);
    if (r.bench_latency > 0) return bench_latency(r);
    return serve(r);
  } catch (const render::GlUnavailable& e) {
    throw app::Unavailable(e.what());
  } catch (const render::VideoUnavailable& e) {
    throw app::Unavailable(e.what());
  }
}

}  // namespace flapsim::view
