// VideoEncoder and VideoSink: the MP4 files are read back with libavformat/libavcodec (codec, size, frame
// count, rate, colours), and the atomicity and determinism promised in render/video_encoder.hpp checked.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "render/video_encoder.hpp"
#include "render/video_sink.hpp"

namespace flapsim::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 96, kHeight = 64, kFps = 10, kFrames = 20;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(FLAPSIM_RENDER_TEST_OUTPUT) / "video" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Frame k: a blue-grey background and a yellow 16 x 16 square moving 3 px right and 1 px down a frame.
Image moving_square(int k) {
  Image image(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool square = x >= 3 * k && x < 3 * k + 16 && y >= 8 + k && y < 24 + k;
      std::uint8_t* p = image.pixel(x, y);
      p[0] = square ? 230 : 40;
      p[1] = square ? 200 : 90;
      p[2] = square ? 40 : 160;
      p[3] = 255;
    }
  return image;
}

// Mean Y, Cb, Cr (8-bit, limited range) the image should have as BT.709 video: ITU-R BT.709-6 Table 3
// (Y' = 0.2126 R + 0.7152 G + 0.0722 B; Cb = (B - Y') / 1.8556, Cr = (R - Y') / 1.5748) quantised per
// Rec. 709 item 3.4 (Y: 16 + 219 Y', C: 128 + 224 C). Linear, so the mean of the pixels' values is the value of
// the mean colour.
std::array<double, 3> expected_ycbcr(const Image& image) {
  double r = 0, g = 0, b = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    r += image.rgba[i];
    g += image.rgba[i + 1];
    b += image.rgba[i + 2];
  }
  const double n = 255.0 * image.width * image.height;
  r /= n, g /= n, b /= n;
  const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return {16 + 219 * luma, 128 + 224 * (b - luma) / 1.8556, 128 + 224 * (r - luma) / 1.5748};
}

struct DecodedVideo {
  AVCodecID codec = AV_CODEC_ID_NONE;
  int width = 0, height = 0;
  AVPixelFormat pixel_format = AV_PIX_FMT_NONE;
  AVRational frame_rate{0, 1};
  double duration_s = 0;
  int packets = 0;
  std::vector<std::array<double, 3>> ycbcr_means;  // per decoded frame, in display order
};

std::array<double, 3> plane_means(const AVFrame& frame) {
  std::array<double, 3> means{};
  for (int plane = 0; plane < 3; ++plane) {
    const int w = plane == 0 ? frame.width : frame.width / 2, h = plane == 0 ? frame.height : frame.height / 2;
    double sum = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) sum += frame.data[plane][y * frame.linesize[plane] + x];
    means[plane] = sum / (w * h);
  }
  return means;
}

DecodedVideo decode(const fs::path& file) {
  DecodedVideo video;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) ADD_FAILURE() << "cannot open " << file;
  if (!format) return video;
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> closer(format,
                                                                      [](AVFormatContext* f) { avformat_close_input(&f); });
  EXPECT_GE(avformat_find_stream_info(format, nullptr), 0);
  EXPECT_EQ(format->nb_streams, 1u);
  const AVStream* stream = format->streams[0];
  video.codec = stream->codecpar->codec_id;
  video.width = stream->codecpar->width;
  video.height = stream->codecpar->height;
  video.frame_rate = stream->avg_frame_rate;
  video.duration_s = stream->duration * av_q2d(stream->time_base);

  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* context = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(context, stream->codecpar);
  EXPECT_EQ(avcodec_open2(context, codec, nullptr), 0);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive_all = [&] {
    while (avcodec_receive_frame(context, frame) == 0) {
      video.pixel_format = static_cast<AVPixelFormat>(frame->format);
      video.ycbcr_means.push_back(plane_means(*frame));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    ++video.packets;
    avcodec_send_packet(context, packet);
    av_packet_unref(packet);
    receive_all();
  }
  avcodec_send_packet(context, nullptr);
  receive_all();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&context);
  return video;
}

void encode_moving_square(const fs::path& file, const VideoOptions& options = {}) {
  VideoEncoder encoder(file, kWidth, kHeight, kFps, options);
  for (int k = 0; k < kFrames; ++k) encoder.add(moving_square(k));
  EXPECT_EQ(encoder.frames(), kFrames);
  encoder.finish();
}

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VideoEncoder, WritesAnH264Mp4WithEveryFrameAtItsRate) {
  const fs::path dir = fresh_dir("moving_square");
  encode_moving_square(dir / "square.mp4");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no partial left

  const DecodedVideo video = decode(dir / "square.mp4");
  EXPECT_EQ(video.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(video.width, kWidth);
  EXPECT_EQ(video.height, kHeight);
  EXPECT_EQ(video.pixel_format, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(av_cmp_q(video.frame_rate, AVRational{kFps, 1}), 0);
  EXPECT_NEAR(video.duration_s, double(kFrames) / kFps, 1e-9);
  EXPECT_EQ(video.packets, kFrames);
  ASSERT_EQ(video.ycbcr_means.size(), std::size_t(kFrames));
  // crf 18 on flat colours: the means come back within a level or two of 8-bit video (measured <= 0.47).
  for (int k = 0; k < kFrames; ++k) {
    const std::array<double, 3> expected = expected_ycbcr(moving_square(k));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(video.ycbcr_means[k][c], expected[c], 1.5) << "frame " << k << " plane " << c;
  }
  // The square moves: consecutive frames differ (a stuck or repeated frame would not).
  EXPECT_NE(video.ycbcr_means[0][1], video.ycbcr_means[kFrames - 1][1]);
}

TEST(VideoEncoder, PicksLibx264OnDebian) {
  // Debian's libavcodec59 depends on libx264-164, so the first choice is always there.
  const fs::path dir = fresh_dir("encoder_name");
  VideoEncoder encoder(dir / "a.mp4", kWidth, kHeight, kFps);
  EXPECT_EQ(encoder.encoder_name(), "libx264");
}

TEST(VideoEncoder, SameFramesGiveTheSameBytes) {
  const fs::path dir = fresh_dir("deterministic");
  encode_moving_square(dir / "first.mp4");
  encode_moving_square(dir / "second.mp4");
  const std::string first = file_bytes(dir / "first.mp4");
  EXPECT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == file_bytes(dir / "second.mp4"));
}

TEST(VideoEncoder, OptionsChangeTheOutput) {
  const fs::path dir = fresh_dir("options");
  encode_moving_square(dir / "fine.mp4", {.crf = 10, .preset = "fast"});
  encode_moving_square(dir / "coarse.mp4", {.crf = 40, .preset = "fast"});
  EXPECT_LT(fs::file_size(dir / "coarse.mp4"), fs::file_size(dir / "fine.mp4"));
}

TEST(VideoEncoder, WithoutFinishLeavesNoFile) {
  const fs::path dir = fresh_dir("unfinished");
  {
    VideoEncoder encoder(dir / "cut.mp4", kWidth, kHeight, kFps);
    for (int k = 0; k < 3; ++k) encoder.add(moving_square(k));
    EXPECT_TRUE(fs::exists(dir / ".cut.partial.mp4"));
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoder, FinishReplacesAnEarlierFileOnlyWhenDone) {
  const fs::path dir = fresh_dir("replace");
  encode_moving_square(dir / "v.mp4");
  const std::string before = file_bytes(dir / "v.mp4");
  {
    VideoEncoder encoder(dir / "v.mp4", kWidth, kHeight, kFps);
    encoder.add(moving_square(0));
  }
  EXPECT_TRUE(file_bytes(dir / "v.mp4") == before);  // the interrupted run left the old file alone
  {
    VideoEncoder encoder(dir / "v.mp4", kWidth, kHeight, kFps);
    encoder.add(moving_square(0));
    encoder.finish();
  }
  EXPECT_EQ(decode(dir / "v.mp4").packets, 1);
}

TEST(VideoEncoder, FinishWithoutFramesIsAnErrorAndLeavesNoFile) {
  const fs::path dir = fresh_dir("empty");
  VideoEncoder encoder(dir / "e.mp4", kWidth, kHeight, kFps);
  EXPECT_THROW(encoder.finish(), std::logic_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoder, BadArgumentsAreInputErrorsBeforeAnyFile) {
  const fs::path dir = fresh_dir("bad_arguments");
  std::ofstream(dir / "plain_file") << "x";
  EXPECT_THROW(VideoEncoder(dir / "plain_file" / "v.mp4", kWidth, kHeight, kFps), InputError);  // unwritable
  EXPECT_THROW(VideoEncoder(dir / "missing" / "v.mp4", kWidth, kHeight, kFps), InputError);
  EXPECT_THROW(VideoEncoder(dir, kWidth, kHeight, kFps), InputError);  // a directory
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", 97, kHeight, kFps), InputError);  // odd width
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", kWidth, 0, kFps), InputError);
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", kWidth, kHeight, 0), InputError);
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", kWidth, kHeight, kFps, {.crf = 52}), InputError);
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", kWidth, kHeight, kFps, {.preset = "quick"}), InputError);
  EXPECT_THROW(VideoEncoder(dir / "v.mp4", kWidth, kHeight, kFps, {.threads = 0}), InputError);
  try {
    VideoEncoder(dir / "v.mp4", 97, 65, kFps);
    ADD_FAILURE() << "no InputError for an odd size";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "v.mp4").string() +
                                         ": video size 97 x 65: width and height must be even (H.264 4:2:0) "
                                         "and in 2 .. 8192");
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // only plain_file
}

TEST(VideoEncoder, AFrameOfTheWrongSizeIsRefused) {
  const fs::path dir = fresh_dir("wrong_frame");
  VideoEncoder encoder(dir / "v.mp4", kWidth, kHeight, kFps);
  EXPECT_THROW(encoder.add(Image(kWidth, kHeight + 2)), std::invalid_argument);
  encoder.add(moving_square(0));
  encoder.finish();
  EXPECT_THROW(encoder.add(moving_square(1)), std::logic_error);
}

TEST(VideoSink, WritesTheFramesItIsGivenInTimeOrder) {
  const fs::path dir = fresh_dir("sink");
  {
    VideoSink sink(dir / "s.mp4", kWidth, kHeight, kFps);
    FrameSink& frames = sink;
    for (int k = 0; k < 5; ++k) frames.add(moving_square(k), 0.01 * k);
    EXPECT_THROW(frames.add(moving_square(5), 0.02), std::invalid_argument);
    frames.finish();
  }
  EXPECT_EQ(decode(dir / "s.mp4").packets, 5);
}

}  // namespace
}  // namespace flapsim::render
