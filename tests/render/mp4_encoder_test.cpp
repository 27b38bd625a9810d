// The MP4 encoder's output is read back with FFmpeg's own demuxer and decoder: the container
// opens, holds as many frames as were added with their durations, and every frame decodes to a
// picture close to the one encoded.
#include "discoverage/render/mp4_encoder.hpp"

#include "discoverage/render/animation_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "discoverage/render/colours.hpp"

namespace dc::render {
namespace {

// A picture with a coloured square that moves by `k` pixels per frame.
Raster movingSquare(int width, int height, int k) {
  Raster r{width, height, std::vector<std::uint32_t>(static_cast<std::size_t>(width) * height,
                                                       0xFF000000u | colours::kUnknown)};
  const std::uint32_t c = 0xFF000000u | toHex(robotColour(0));
  for (int y = 10; y < 26; ++y)
    for (int x = 2 * k; x < 2 * k + 16 && x < width; ++x) r.argb[static_cast<std::size_t>(y) * width + x] = c;
  return r;
}

struct Decoded {
  int packets = 0;
  int frames = 0;
  int width = 0, height = 0;
  std::int64_t duration_cs = 0;  // sum of the packets' durations
  std::string codec;
  double mean_luma_error = 0.0;  // of the last frame's unknown-grey background
};

// Demuxes and decodes an MP4 held in memory.
Decoded decode(const std::vector<std::uint8_t>& mp4) {
  struct Reader {
    const std::vector<std::uint8_t>* bytes;
    std::size_t pos = 0;
  } reader{&mp4};
  auto read = [](void* opaque, std::uint8_t* buf, int size) -> int {
    auto* r = static_cast<Reader*>(opaque);
    const std::size_t n = std::min(static_cast<std::size_t>(size), r->bytes->size() - r->pos);
    if (n == 0) return AVERROR_EOF;
    std::memcpy(buf, r->bytes->data() + r->pos, n);
    r->pos += n;
    return static_cast<int>(n);
  };
  auto seek = [](void* opaque, std::int64_t offset, int whence) -> std::int64_t {
    auto* r = static_cast<Reader*>(opaque);
    if (whence == AVSEEK_SIZE) return static_cast<std::int64_t>(r->bytes->size());
    const std::int64_t base = (whence & ~AVSEEK_FORCE) == SEEK_CUR   ? static_cast<std::int64_t>(r->pos)
                              : (whence & ~AVSEEK_FORCE) == SEEK_END ? static_cast<std::int64_t>(r->bytes->size())
                                                                      : 0;
    if (base + offset < 0 || base + offset > static_cast<std::int64_t>(r->bytes->size())) return -1;
    r->pos = static_cast<std::size_t>(base + offset);
    return base + offset;
  };
  constexpr int kBuffer = 4096;
  AVIOContext* io = avio_alloc_context(static_cast<unsigned char*>(av_malloc(kBuffer)), kBuffer, 0, &reader,
                                       read, nullptr, seek);
  AVFormatContext* fmt = avformat_alloc_context();
  fmt->pb = io;
  Decoded d;
  if (avformat_open_input(&fmt, nullptr, nullptr, nullptr) < 0) throw std::runtime_error("not an MP4");
  if (avformat_find_stream_info(fmt, nullptr) < 0) throw std::runtime_error("no stream info");
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) throw std::runtime_error("no video stream");
  AVStream* stream = fmt->streams[s];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, stream->codecpar);
  if (avcodec_open2(dec, codec, nullptr) < 0) throw std::runtime_error("no decoder");
  d.codec = codec->name;
  d.width = dec->width;
  d.height = dec->height;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      ++d.frames;
      // Background luma: unknown grey 0xBEBEBE is Y = 16 + 219 * 190 / 255 in BT.601 limited range.
      double err = 0.0;
      int n = 0;
      for (int y = 30; y < frame->height - 1; ++y)  // not the padding row and column
        for (int x = 0; x < frame->width - 1; ++x, ++n)
          err += std::abs(frame->data[0][y * frame->linesize[0] + x] - (16.0 + 219.0 * 190.0 / 255.0));
      d.mean_luma_error = n ? err / n : 0.0;
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s) {
      ++d.packets;
      d.duration_cs += av_rescale_q(pkt->duration, stream->time_base, AVRational{1, 100});
      avcodec_send_packet(dec, pkt);
      receive();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  av_freep(&io->buffer);
  avio_context_free(&io);
  return d;
}

TEST(Mp4Encoder, WritesAVideoThatDecodesToEveryFrameWithItsDuration) {
  ASSERT_TRUE(mp4Available());
  constexpr int kWidth = 81, kHeight = 45, kFrames = 23;  // odd sizes: padded to even
  std::vector<std::uint8_t> file;
  int sink_calls = 0;
  Mp4Encoder enc(kWidth, kHeight, [&](std::span<const std::uint8_t> b) {
    file.insert(file.end(), b.begin(), b.end());
    ++sink_calls;
  });
  std::int64_t total_cs = 0;
  for (int k = 0; k < kFrames; ++k) {
    const int delay = k + 1 == kFrames ? 200 : 5;  // the last frame held, as `run --animate` does
    enc.addFrame(movingSquare(kWidth, kHeight, k), delay);
    total_cs += delay;
  }
  EXPECT_EQ(enc.frameCount(), kFrames);
  EXPECT_TRUE(file.empty());  // nothing reaches the sink before finish()
  enc.finish();
  EXPECT_EQ(sink_calls, 1);
  ASSERT_GT(file.size(), 100u);
  EXPECT_EQ(std::string(file.begin() + 4, file.begin() + 8), "ftyp");

  const Decoded d = decode(file);
  EXPECT_EQ(d.packets, kFrames);
  EXPECT_EQ(d.frames, kFrames);
  EXPECT_EQ(d.width, kWidth + 1);
  EXPECT_EQ(d.height, kHeight + 1);
  EXPECT_EQ(d.duration_cs, total_cs);
  EXPECT_LT(d.mean_luma_error, 1.0);  // the picture survives the encoding
  EXPECT_TRUE(enc.codecName() == "libx264" || enc.codecName() == "mpeg4") << enc.codecName();
}

TEST(Mp4Encoder, MadeThroughTheAnimationInterfaceDecodesToEveryFrame) {
  std::vector<std::uint8_t> file;
  const Result<AnimationFormat> format = animationFormatOf("clip.MP4");
  ASSERT_TRUE(format) << format.error().message;
  ASSERT_EQ(format.value(), AnimationFormat::Mp4);
  std::unique_ptr<AnimationEncoder> enc = makeAnimationEncoder(
      format.value(), 64, 48, [&](std::span<const std::uint8_t> b) { file.insert(file.end(), b.begin(), b.end()); });
  for (int k = 0; k < 6; ++k) enc->addFrame(movingSquare(64, 48, k), 5);
  enc->finish();
  EXPECT_EQ(enc->frameCount(), 6);
  const Decoded d = decode(file);
  EXPECT_EQ(d.frames, 6);
  EXPECT_EQ(d.width, 64);
  EXPECT_EQ(d.height, 48);
  EXPECT_EQ(d.duration_cs, 30);
  EXPECT_LT(d.mean_luma_error, 1.0);
}

TEST(Mp4Encoder, SameFramesSameBytes) {
  auto encode = [] {
    std::vector<std::uint8_t> file;
    Mp4Encoder enc(64, 48, [&](std::span<const std::uint8_t> b) { file.assign(b.begin(), b.end()); });
    for (int k = 0; k < 8; ++k) enc.addFrame(movingSquare(64, 48, k), 5);
    enc.finish();
    return file;
  };
  EXPECT_EQ(encode(), encode());
}

TEST(Mp4Encoder, TheSinksExceptionReachesTheCaller) {
  Mp4Encoder enc(32, 32, [](std::span<const std::uint8_t>) { throw std::runtime_error("disk full"); });
  enc.addFrame(movingSquare(32, 32, 0), 5);
  EXPECT_THROW(enc.finish(), std::runtime_error);
}

}  // namespace
}  // namespace dc::render
