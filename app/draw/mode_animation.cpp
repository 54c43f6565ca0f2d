#include "app/draw/mode_animation.hpp"

#include <cmath>
#include <numbers>

#include "app/commands.hpp"
#include "app/figure.hpp"
#include "app/output_dir.hpp"
#include "app/progress.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"
#include "core/io/staged_output.hpp"
#include "core/scene/modes_figure.hpp"
#include "render/frame_sink.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/video_sink.hpp"

namespace flapsim::app {

void check_mode_animation(const ModeAnimation& a, int modes) {
  const Dimensions size = parse_image_size(a.size);
  if (size.first % 2 != 0 || size.second % 2 != 0)
    throw InputError("--size: a video needs an even width and height (4:2:0 chroma), got " + a.size);
  render::parse_gl_backend(a.gl, "--gl");
  if (a.mode < 1) throw InputError("--animate: expected a mode number >= 1, got " + std::to_string(a.mode));
  if (a.mode > modes)
    throw InputError("--animate: mode " + std::to_string(a.mode) + " asked for, but only " + std::to_string(modes) +
                     " modes are computed (raise -n)");
}

int animate_mode(const ModesResult& result, const ModeAnimation& a, const std::filesystem::path& dir) {
  check_mode_animation(a, static_cast<int>(result.modes.size()));
  const Dimensions size = parse_image_size(a.size);
  const Mode& mode = result.modes[a.mode - 1];
  const double exaggeration = 0.25 * result.model.wing.span();  // as the modes figure draws it
  const std::string name = "mode_" + std::to_string(a.mode);
  StagedOutput out(dir, print_note);
  try {
    render::OffscreenRenderer renderer(render::parse_gl_backend(a.gl, "--gl"), size.first, size.second,
                                       render::kAnimationSamples);
    render::PngSequenceSink frames(out.file(name + "/frames"));
    render::VideoSink video(out.file(name + ".mp4"), size.first, size.second, a.fps);
    const StopRequest stop;
    const int total = a.periods * a.frames_per_period;
    Progress progress(name + " frames", total, !a.quiet);
    for (int k = 0; k < total; ++k) {
      stop.throw_if_requested();
      const double phase = 2 * std::numbers::pi * k / a.frames_per_period;
      const render::Image image = renderer.render(scene::mode_scene(result.model, mode, exaggeration, phase));
      const double t = static_cast<double>(k) / a.fps;  // video time: the oscillation slowed down
      frames.add(image, t);
      video.add(image, t);
      progress.update(k + 1);
    }
    progress.finish();
    video.finish();
    out.commit();
    return total;
  } catch (const render::GlUnavailable& e) {
    throw Unavailable(e.what());
  } catch (const render::VideoUnavailable& e) {
    throw Unavailable(e.what());
  }
}

}  // namespace flapsim::app
