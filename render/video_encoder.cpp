#include "render/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <array>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/common/errors.hpp"

namespace flapsim::render {
namespace {

constexpr std::array<std::string_view, 10> kX264Presets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                           "medium",    "slow",      "slower",   "veryslow", "placebo"};

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct ScalerDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
struct FormatContextDeleter {
  void operator()(AVFormatContext* f) const {
    if (f->pb) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;

void check_options(const std::filesystem::path& path, int width, int height, int fps, const VideoOptions& options) {
  const std::string file = path.string();
  if (width < 2 || height < 2 || width > 8192 || height > 8192 || width % 2 || height % 2)
    throw InputError(file, 0,
                     "video size " + std::to_string(width) + " x " + std::to_string(height) +
                         ": width and height must be even (H.264 4:2:0) and in 2 .. 8192");
  if (fps < 1 || fps > 240) throw InputError(file, 0, "video fps " + std::to_string(fps) + ": expected 1 .. 240");
  if (options.crf < 0 || options.crf > 51)
    throw InputError(file, 0, "video crf " + std::to_string(options.crf) + ": expected 0 .. 51");
  if (std::find(kX264Presets.begin(), kX264Presets.end(), options.preset) == kX264Presets.end())
    throw InputError(file, 0, "video preset \"" + options.preset + "\": expected ultrafast .. veryslow or placebo");
  if (options.threads < 1 || options.threads > 64)
    throw InputError(file, 0, "video threads " + std::to_string(options.threads) + ": expected 1 .. 64");
  if (path.filename().empty() || std::filesystem::is_directory(path))
    throw InputError(file, 0, "the video path names a directory, not a file");
}

bool supports_yuv420p(const AVCodec* codec) {
  if (!codec->pix_fmts) return true;  // the encoder does not say: try it
  for (const AVPixelFormat* f = codec->pix_fmts; *f != AV_PIX_FMT_NONE; ++f)
    if (*f == AV_PIX_FMT_YUV420P) return true;
  return false;
}

// libx264 first (Debian's libavcodec has it), then Cisco's OpenH264, then whatever else encodes H.264
// (hardware encoders, which mostly refuse software frames and are skipped).
std::vector<std::string> encoder_names() {
  std::vector<std::string> names = {"libx264", "libopenh264"};
  void* iterator = nullptr;
  while (const AVCodec* codec = av_codec_iterate(&iterator))
    if (av_codec_is_encoder(codec) && codec->id == AV_CODEC_ID_H264 &&
        std::find(names.begin(), names.end(), codec->name) == names.end())
      names.emplace_back(codec->name);
  return names;
}

}  // namespace

struct VideoEncoder::State {
  std::filesystem::path path, partial;
  int width = 0, height = 0;
  std::string encoder_name;
  std::unique_ptr<AVFormatContext, FormatContextDeleter> format;
  CodecContextPtr codec;
  std::unique_ptr<AVFrame, FrameDeleter> frame;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  std::unique_ptr<SwsContext, ScalerDeleter> scaler;
  AVStream* stream = nullptr;
  int frames = 0;
  bool finished = false;

  void fail_io(const std::string& what, int code) const {
    throw InputError(path.string(), 0, what + ": " + av_message(code));
  }
  // Writes every packet the encoder has ready.
  void drain() {
    for (;;) {
      const int received = avcodec_receive_packet(codec.get(), packet.get());
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      if (received < 0) throw std::runtime_error(encoder_name + ": encoding failed: " + av_message(received));
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int written = av_interleaved_write_frame(format.get(), packet.get()); written < 0)
        fail_io("cannot write the video", written);
    }
  }
};

namespace {

// Opens the first H.264 encoder that accepts the settings; throws VideoUnavailable naming each one tried.
CodecContextPtr open_h264_encoder(int width, int height, int fps, const VideoOptions& options, bool global_header,
                                  std::string& name) {
  std::string tried;
  for (const std::string& candidate : encoder_names()) {
    tried += (tried.empty() ? "" : ", ") + candidate;
    const AVCodec* codec = avcodec_find_encoder_by_name(candidate.c_str());
    if (!codec) {
      tried += " (not in this libavcodec)";
      continue;
    }
    if (!supports_yuv420p(codec)) {
      tried += " (no yuv420p input)";
      continue;
    }
    CodecContextPtr context(avcodec_alloc_context3(codec));
    context->width = width;
    context->height = height;
    context->pix_fmt = AV_PIX_FMT_YUV420P;
    context->time_base = {1, fps};
    context->framerate = {fps, 1};
    context->gop_size = 2 * fps;  // a key frame every 2 s: players can seek
    context->thread_count = options.threads;
    context->flags |= AV_CODEC_FLAG_BITEXACT;
    if (global_header) context->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    // BT.709 limited range, as the RGB -> YUV conversion makes it (players assume it for HD).
    context->colorspace = AVCOL_SPC_BT709;
    context->color_primaries = AVCOL_PRI_BT709;
    context->color_trc = AVCOL_TRC_BT709;
    context->color_range = AVCOL_RANGE_MPEG;
    if (candidate == "libx264") {
      av_opt_set(context->priv_data, "preset", options.preset.c_str(), 0);
      av_opt_set_int(context->priv_data, "crf", options.crf, 0);
    }
    if (const int opened = avcodec_open2(context.get(), codec, nullptr); opened < 0) {
      tried += " (" + av_message(opened) + ")";
      continue;
    }
    name = candidate;
    return context;
  }
  throw VideoUnavailable("no H.264 encoder could be opened; tried " + tried);
}

}  // namespace

VideoEncoder::VideoEncoder(std::filesystem::path path, int width, int height, int fps, const VideoOptions& options)
    : state_(std::make_unique<State>()) {
  check_options(path, width, height, fps, options);
  av_log_set_level(AV_LOG_QUIET);  // x264's statistics and libav's warnings: failures reach the user as exceptions
  State& s = *state_;
  s.path = std::move(path);
  s.partial = s.path.parent_path() / ("." + s.path.stem().string() + ".partial.mp4");
  s.width = width;
  s.height = height;

  AVFormatContext* format = nullptr;
  if (const int made = avformat_alloc_output_context2(&format, nullptr, "mp4", s.partial.c_str()); made < 0)
    throw std::runtime_error("libavformat has no MP4 muxer: " + av_message(made));
  s.format.reset(format);
  format->flags |= AVFMT_FLAG_BITEXACT;  // no library version in the file
  if (const int opened = avio_open(&format->pb, s.partial.c_str(), AVIO_FLAG_WRITE); opened < 0)
    s.fail_io("cannot create the video file", opened);

  try {
    s.codec = open_h264_encoder(width, height, fps, options, format->oformat->flags & AVFMT_GLOBALHEADER,
                                s.encoder_name);
    s.stream = avformat_new_stream(format, nullptr);
    if (!s.stream) throw std::bad_alloc();
    s.stream->time_base = s.codec->time_base;
    s.stream->avg_frame_rate = s.codec->framerate;
    avcodec_parameters_from_context(s.stream->codecpar, s.codec.get());

    AVDictionary* muxer_options = nullptr;
    av_dict_set(&muxer_options, "movflags", "+faststart", 0);  // index first: plays while downloading
    const int header = avformat_write_header(format, &muxer_options);
    av_dict_free(&muxer_options);
    if (header < 0) s.fail_io("cannot write the MP4 header", header);

    s.frame.reset(av_frame_alloc());
    s.packet.reset(av_packet_alloc());
    if (!s.frame || !s.packet) throw std::bad_alloc();
    s.frame->format = AV_PIX_FMT_YUV420P;
    s.frame->width = width;
    s.frame->height = height;
    if (av_frame_get_buffer(s.frame.get(), 0) < 0) throw std::bad_alloc();

    // SWS_BITEXACT: the same YUV on every CPU, whichever SIMD path swscale picks.
    s.scaler.reset(sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                                  SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr));
    if (!s.scaler) throw std::runtime_error("swscale cannot convert RGBA to yuv420p");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(s.scaler.get(), bt709, /*srcRange full*/ 1, bt709, /*dstRange limited*/ 0, 0, 1 << 16,
                             1 << 16);
  } catch (...) {
    s.format.reset();
    std::error_code ignored;
    std::filesystem::remove(s.partial, ignored);
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!state_ || state_->finished) return;
  state_->format.reset();  // closes the partial file before removing it
  std::error_code ignored;
  std::filesystem::remove(state_->partial, ignored);
}

void VideoEncoder::add(const Image& image) {
  State& s = *state_;
  if (s.finished) throw std::logic_error("VideoEncoder::add after finish()");
  if (image.width != s.width || image.height != s.height ||
      image.rgba.size() != static_cast<std::size_t>(s.width) * s.height * 4)
    throw std::invalid_argument("VideoEncoder::add: a " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " image for a " + std::to_string(s.width) + " x " +
                                std::to_string(s.height) + " video");
  if (av_frame_make_writable(s.frame.get()) < 0) throw std::bad_alloc();  // the encoder may still hold it
  const std::uint8_t* source[] = {image.rgba.data()};
  const int source_stride[] = {4 * image.width};
  sws_scale(s.scaler.get(), source, source_stride, 0, s.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames;
  if (const int sent = avcodec_send_frame(s.codec.get(), s.frame.get()); sent < 0)
    throw std::runtime_error(s.encoder_name + ": encoding failed: " + av_message(sent));
  ++s.frames;
  s.drain();
}

void VideoEncoder::finish() {
  State& s = *state_;
  if (s.finished) throw std::logic_error("VideoEncoder::finish called twice");
  if (s.frames == 0) {
    s.format.reset();
    std::filesystem::remove(s.partial);
    s.finished = true;
    throw std::logic_error("VideoEncoder::finish: no frame was added to " + s.path.string());
  }
  avcodec_send_frame(s.codec.get(), nullptr);  // enter draining mode
  s.drain();
  if (const int trailer = av_write_trailer(s.format.get()); trailer < 0)
    s.fail_io("cannot write the MP4 index", trailer);
  if (const int closed = avio_closep(&s.format->pb); closed < 0) s.fail_io("cannot close the video file", closed);
  std::error_code error;
  std::filesystem::rename(s.partial, s.path, error);
  if (error) throw InputError(s.path.string(), 0, "cannot move the finished video into place: " + error.message());
  s.finished = true;
}

const std::string& VideoEncoder::encoder_name() const { return state_->encoder_name; }
int VideoEncoder::frames() const { return state_->frames; }

}  // namespace flapsim::render
