#include "discoverage/render/gif_encoder.hpp"

#include <gif_lib.h>

#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <unordered_map>
#include <vector>

#include "discoverage/render/colours.hpp"

namespace dc::render {
namespace {

constexpr int kCubeLevels = 6;  // 6x6x6 = 216 cube entries

struct Palette {
  std::array<std::uint32_t, 256> colour{};
  int exact_count = 0;
  int cube_start = 0;
  int grey_start = 0;
  int grey_count = 0;
};

const Palette& palette() {
  static const Palette p = [] {
    Palette pal;
    std::vector<std::uint32_t> exact{colours::kUnknown, colours::kFree,     colours::kFrontier,
                                     colours::kObstacle, colours::kVoid,    colours::kInk,
                                     colours::kOptimum};
    for (int r = 0; r < kRobotColourCount; ++r) {
      exact.push_back(toHex(robotColour(r)));
      // The partition tint of map_picture.cpp (22 % of the robot colour over white).
      exact.push_back(toHex(mix(hexColour(colours::kFree), robotColour(r), 0.22)));
    }
    int i = 0;
    for (std::uint32_t c : exact) pal.colour[i++] = c;
    pal.exact_count = i;
    pal.cube_start = i;
    for (int r = 0; r < kCubeLevels; ++r)
      for (int g = 0; g < kCubeLevels; ++g)
        for (int b = 0; b < kCubeLevels; ++b)
          pal.colour[i++] = static_cast<std::uint32_t>((r * 51) << 16 | (g * 51) << 8 | (b * 51));
    pal.grey_start = i;
    pal.grey_count = 256 - i;
    for (int k = 0; i < 256; ++k, ++i) {
      const auto v = static_cast<std::uint32_t>(std::lround(255.0 * (k + 0.5) / pal.grey_count));
      pal.colour[i] = v << 16 | v << 8 | v;
    }
    return pal;
  }();
  return p;
}

int distance2(std::uint32_t a, std::uint32_t b) {
  const int dr = int((a >> 16) & 0xFF) - int((b >> 16) & 0xFF);
  const int dg = int((a >> 8) & 0xFF) - int((b >> 8) & 0xFF);
  const int db = int(a & 0xFF) - int(b & 0xFF);
  return dr * dr + dg * dg + db * db;
}

// What giflib writes through: the caller's sink, and the exception it threw, kept here because an
// exception must not unwind through giflib's C frames.
struct SinkState {
  GifEncoder::Sink sink;
  std::exception_ptr error;
};

int giflibOutput(GifFileType* gif, const GifByteType* data, int length) {
  auto* state = static_cast<SinkState*>(gif->UserData);
  if (state->error) return 0;
  try {
    state->sink(std::span<const std::uint8_t>(data, static_cast<std::size_t>(length)));
  } catch (...) {
    state->error = std::current_exception();
    return 0;  // a short write: giflib reports E_GIF_ERR_WRITE_FAILED
  }
  return length;
}

// The sink's own exception goes on to the caller; giflib's only other failure with valid
// arguments is memory. Anything else is a bug here, not an outcome a caller could handle.
[[noreturn]] void fail(const SinkState& state, const char* what, int code) {
  if (state.error) std::rethrow_exception(state.error);
  if (code == E_GIF_ERR_NOT_ENOUGH_MEM) throw std::bad_alloc();
  const char* msg = GifErrorString(code);
  std::fprintf(stderr, "GIF encoder: %s: %s\n", what, msg ? msg : "unknown error");
  std::abort();
}

}  // namespace

int gifPaletteIndex(std::uint32_t rgb) {
  rgb &= 0xFFFFFF;
  const Palette& p = palette();
  for (int i = 0; i < p.exact_count; ++i)
    if (p.colour[i] == rgb) return i;
  auto level = [](std::uint32_t v) { return static_cast<int>((v + 25) / 51); };
  const int cube = p.cube_start + level((rgb >> 16) & 0xFF) * 36 + level((rgb >> 8) & 0xFF) * 6 + level(rgb & 0xFF);
  int best = cube, best_d = distance2(rgb, p.colour[cube]);
  // Near-greys (anti-aliased edges on grey cells) often sit closer to the grey ramp.
  const std::uint32_t mean = (((rgb >> 16) & 0xFF) + ((rgb >> 8) & 0xFF) + (rgb & 0xFF)) / 3;
  const int g = p.grey_start + std::min(p.grey_count - 1, static_cast<int>(mean * p.grey_count / 256));
  if (distance2(rgb, p.colour[g]) < best_d) best = g, best_d = distance2(rgb, p.colour[g]);
  for (int i = 0; i < p.exact_count; ++i)
    if (distance2(rgb, p.colour[i]) < best_d) best = i, best_d = distance2(rgb, p.colour[i]);
  return best;
}

std::uint32_t gifPaletteColour(int index) {
  assert(index >= 0 && index < 256);
  return palette().colour[static_cast<std::size_t>(index)];
}

struct GifEncoder::Impl {
  SinkState out;
  GifFileType* gif = nullptr;
  int width = 0, height = 0;
  std::vector<GifByteType> previous, current;
  std::unordered_map<std::uint32_t, GifByteType> cache;
  bool finished = false;
};

GifEncoder::GifEncoder(int width, int height, Sink sink) : impl_(std::make_unique<Impl>()) {
  assert(width > 0 && height > 0 && width <= 65535 && height <= 65535 && sink);
  impl_->out.sink = std::move(sink);
  impl_->width = width;
  impl_->height = height;
  int err = 0;
  impl_->gif = EGifOpen(&impl_->out, giflibOutput, &err);
  if (!impl_->gif) fail(impl_->out, "open", err);
  EGifSetGifVersion(impl_->gif, true);
  std::array<GifColorType, 256> map{};
  for (int i = 0; i < 256; ++i) {
    const std::uint32_t c = gifPaletteColour(i);
    map[static_cast<std::size_t>(i)] = {GifByteType(c >> 16), GifByteType(c >> 8), GifByteType(c)};
  }
  ColorMapObject* cmap = GifMakeMapObject(256, map.data());
  const int ok = EGifPutScreenDesc(impl_->gif, width, height, 8, gifPaletteIndex(colours::kBackground), cmap);
  GifFreeMapObject(cmap);
  if (ok != GIF_OK) fail(impl_->out, "screen descriptor", impl_->gif->Error);
  // NETSCAPE2.0 application extension: loop for ever.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(impl_->gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
      EGifPutExtensionBlock(impl_->gif, 11, "NETSCAPE2.0") != GIF_OK ||
      EGifPutExtensionBlock(impl_->gif, 3, loop) != GIF_OK || EGifPutExtensionTrailer(impl_->gif) != GIF_OK)
    fail(impl_->out, "loop extension", impl_->gif->Error);
}

GifEncoder::~GifEncoder() {
  if (impl_ && impl_->gif) {
    int err = 0;
    EGifCloseFile(impl_->gif, &err);
  }
}

void GifEncoder::addFrame(const Raster& frame, int delay_cs) {
  Impl& m = *impl_;
  assert(!m.finished && frame.width == m.width && frame.height == m.height);
  assert(delay_cs >= 1 && delay_cs <= 65535);
  m.current.resize(static_cast<std::size_t>(m.width) * m.height);
  for (std::size_t i = 0; i < m.current.size(); ++i) {
    const std::uint32_t c = frame.argb[i] & 0xFFFFFF;
    auto it = m.cache.find(c);
    if (it == m.cache.end()) it = m.cache.emplace(c, static_cast<GifByteType>(gifPaletteIndex(c))).first;
    m.current[i] = it->second;
  }
  // Only the changed rectangle is stored; the rest of the previous frame stays on screen.
  int x0 = 0, y0 = 0, x1 = m.width - 1, y1 = m.height - 1;
  if (m.previous.size() == m.current.size()) {
    x0 = m.width, y0 = m.height, x1 = -1, y1 = -1;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * m.width + x;
        if (m.current[i] == m.previous[i]) continue;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    if (x1 < 0) x0 = y0 = x1 = y1 = 0;  // unchanged: a one-pixel frame keeps the timing
  }
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay_cs;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const std::size_t len = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(m.gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len), ext) != GIF_OK)
    fail(impl_->out, "graphics control", m.gif->Error);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  if (EGifPutImageDesc(m.gif, x0, y0, w, h, false, nullptr) != GIF_OK) fail(impl_->out, "image descriptor", m.gif->Error);
  for (int y = y0; y <= y1; ++y)
    if (EGifPutLine(m.gif, &m.current[static_cast<std::size_t>(y) * m.width + x0], w) != GIF_OK)
      fail(impl_->out, "image data", m.gif->Error);
  m.previous.swap(m.current);
  ++frames_;
}

void GifEncoder::finish() {
  Impl& m = *impl_;
  assert(!m.finished);
  m.finished = true;
  int err = 0;
  GifFileType* gif = m.gif;
  m.gif = nullptr;
  if (EGifCloseFile(gif, &err) != GIF_OK) fail(impl_->out, "close", err);
}

}  // namespace dc::render
