#include "discoverage/render/mp4_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <new>
#include <vector>

#include "discoverage/render/colours.hpp"

namespace dc::render {
namespace {

constexpr AVRational kCentiseconds{1, 100};
constexpr int kIoBufferBytes = 1 << 16;

// The MP4 file being written: libavformat writes, seeks back to patch box sizes, and writes on.
struct MemoryFile {
  std::vector<std::uint8_t> bytes;
  std::size_t pos = 0;
};

int writeMemory(void* opaque, std::uint8_t* data, int length) {
  auto* f = static_cast<MemoryFile*>(opaque);
  const auto n = static_cast<std::size_t>(length);
  // No exception may unwind through FFmpeg's C frames: running out of memory is reported as
  // FFmpeg's own ENOMEM, which fail() turns back into std::bad_alloc.
  try {
    if (f->pos + n > f->bytes.size()) f->bytes.resize(f->pos + n);
  } catch (const std::bad_alloc&) {
    return AVERROR(ENOMEM);
  }
  std::memcpy(f->bytes.data() + f->pos, data, n);
  f->pos += n;
  return length;
}

std::int64_t seekMemory(void* opaque, std::int64_t offset, int whence) {
  auto* f = static_cast<MemoryFile*>(opaque);
  const auto size = static_cast<std::int64_t>(f->bytes.size());
  if (whence == AVSEEK_SIZE) return size;
  std::int64_t to = offset;
  switch (whence & ~AVSEEK_FORCE) {
    case SEEK_SET: break;
    case SEEK_CUR: to += static_cast<std::int64_t>(f->pos); break;
    case SEEK_END: to += size; break;
    default: return AVERROR(EINVAL);
  }
  if (to < 0) return AVERROR(EINVAL);
  f->pos = static_cast<std::size_t>(to);
  return to;
}

// With valid arguments FFmpeg fails only for want of memory; anything else is a bug here (or a
// broken FFmpeg installation), not an outcome a caller could handle.
void check(int code, const char* what) {
  if (code >= 0) return;
  if (code == AVERROR(ENOMEM)) throw std::bad_alloc();
  char msg[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, msg, sizeof msg);
  std::fprintf(stderr, "MP4 encoder: %s: %s\n", what, msg);
  std::abort();
}

template <typename T>
T* checkAlloc(T* p) {
  if (!p) throw std::bad_alloc();
  return p;
}

// libx264 (H.264, plays everywhere) when Debian's FFmpeg has it, else FFmpeg's own MPEG-4 Part 2.
const AVCodec* findEncoder() {
  if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
  return avcodec_find_encoder(AV_CODEC_ID_MPEG4);
}

}  // namespace

bool mp4Available() { return findEncoder() != nullptr; }

struct Mp4Encoder::Impl {
  Sink sink;
  MemoryFile file;
  int width = 0, height = 0;    // of the rasters
  int padded_w = 0, padded_h = 0;  // of the video (even)
  std::string codec_name;
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::vector<std::uint32_t> padded;        // the raster with its padding column/row
  std::map<std::int64_t, int> durations;    // frame pts -> delay [cs], until its packet is out
  std::int64_t next_pts = 0;                // [cs]
  bool finished = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (io) av_freep(&io->buffer);
    avio_context_free(&io);
    avformat_free_context(format);
  }

  // Writes every packet the encoder has ready (all of them once it is flushed).
  void drain() {
    for (;;) {
      const int got = avcodec_receive_packet(codec, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "receive packet");
      // Each frame keeps its own delay, the last one included: the muxer takes the last
      // sample's duration from its packet.
      const auto d = durations.find(packet->pts);
      assert(d != durations.end());
      packet->duration = d->second;
      durations.erase(d);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "write packet");
    }
  }
};

Mp4Encoder::Mp4Encoder(int width, int height, Sink sink) : impl_(std::make_unique<Impl>()) {
  assert(width > 0 && height > 0 && sink);
  Impl& m = *impl_;
  m.sink = std::move(sink);
  m.width = width;
  m.height = height;
  m.padded_w = width + width % 2;
  m.padded_h = height + height % 2;
  const AVCodec* codec = findEncoder();
  assert(codec && "Mp4Encoder needs mp4Available()");
  m.codec_name = codec->name;
  av_log_set_level(AV_LOG_ERROR);  // libx264 reports its settings at the info level

  check(avformat_alloc_output_context2(&m.format, nullptr, "mp4", nullptr), "mp4 muxer");
  auto* buffer = static_cast<unsigned char*>(checkAlloc(av_malloc(kIoBufferBytes)));
  m.io = avio_alloc_context(buffer, kIoBufferBytes, 1, &m.file, nullptr, writeMemory, seekMemory);
  if (!m.io) {
    av_free(buffer);
    throw std::bad_alloc();
  }
  m.format->pb = m.io;
  m.format->flags |= AVFMT_FLAG_CUSTOM_IO;

  m.stream = checkAlloc(avformat_new_stream(m.format, nullptr));
  m.codec = checkAlloc(avcodec_alloc_context3(codec));
  AVCodecContext* c = m.codec;
  c->width = m.padded_w;
  c->height = m.padded_h;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = kCentiseconds;
  c->framerate = {20, 1};  // nominal: frames carry their own durations
  c->gop_size = 50;         // a key frame at least every 50 frames, for seeking
  c->thread_count = 1;      // one core, and the same bytes on every run
  // No B-frames: packets then leave in display order, and the muxer takes the duration of the
  // last frame (held 2 s at the end of a run) from the last packet it gets.
  c->max_b_frames = 0;
  // swscale converts with the BT.601 matrix into limited range; say so in the stream.
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  if (m.codec_name == "libx264") {
    // Flat map colours with sharp edges: the "animation" tuning keeps them crisp; CRF 20 is
    // visually lossless for them at a small size. On the office run "veryfast" makes a file 1 %
    // larger than "medium" does, in 60 % of the CPU time and half the memory.
    av_opt_set(c->priv_data, "preset", "veryfast", 0);
    av_opt_set(c->priv_data, "tune", "animation", 0);
    av_opt_set(c->priv_data, "crf", "20", 0);
  } else {
    c->flags |= AV_CODEC_FLAG_QSCALE;
    c->global_quality = FF_QP2LAMBDA * 3;
  }
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(avcodec_open2(c, codec, nullptr), "open encoder");
  check(avcodec_parameters_from_context(m.stream->codecpar, c), "stream parameters");
  m.stream->time_base = c->time_base;
  check(avformat_write_header(m.format, nullptr), "header");

  m.frame = checkAlloc(av_frame_alloc());
  m.frame->format = c->pix_fmt;
  m.frame->width = c->width;
  m.frame->height = c->height;
  check(av_frame_get_buffer(m.frame, 0), "frame buffer");
  m.packet = checkAlloc(av_packet_alloc());
  // AV_PIX_FMT_RGB32 is 0xAARRGGBB in native byte order: Raster's pixels as they are.
  m.sws = checkAlloc(sws_getContext(m.padded_w, m.padded_h, AV_PIX_FMT_RGB32, m.padded_w, m.padded_h,
                                    AV_PIX_FMT_YUV420P, SWS_POINT | SWS_ACCURATE_RND, nullptr,
                                    nullptr, nullptr));
  m.padded.assign(static_cast<std::size_t>(m.padded_w) * m.padded_h,
                  0xFF000000u | colours::kBackground);
}

Mp4Encoder::~Mp4Encoder() = default;

const std::string& Mp4Encoder::codecName() const { return impl_->codec_name; }

void Mp4Encoder::addFrame(const Raster& raster, int delay_cs) {
  Impl& m = *impl_;
  assert(!m.finished && raster.width == m.width && raster.height == m.height);
  assert(delay_cs >= 1);
  for (int y = 0; y < m.height; ++y)
    std::copy_n(raster.argb.begin() + static_cast<std::ptrdiff_t>(y) * m.width, m.width,
                m.padded.begin() + static_cast<std::ptrdiff_t>(y) * m.padded_w);
  check(av_frame_make_writable(m.frame), "frame");
  const std::uint8_t* src[1] = {reinterpret_cast<const std::uint8_t*>(m.padded.data())};
  const int src_stride[1] = {m.padded_w * 4};
  sws_scale(m.sws, src, src_stride, 0, m.padded_h, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts;
  m.durations.emplace(m.next_pts, delay_cs);
  m.next_pts += delay_cs;
  check(avcodec_send_frame(m.codec, m.frame), "send frame");
  m.drain();
  ++frames_;
}

void Mp4Encoder::finish() {
  Impl& m = *impl_;
  assert(!m.finished);
  m.finished = true;
  check(avcodec_send_frame(m.codec, nullptr), "flush");
  m.drain();
  check(av_write_trailer(m.format), "trailer");
  avio_flush(m.io);
  m.sink(m.file.bytes);
}

}  // namespace dc::render
