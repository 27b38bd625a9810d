#pragma once
// Animated GIF encoder (giflib) that streams: each frame is encoded when it is added and its bytes
// go straight to a caller-supplied sink (e.g. dc::io::AtomicFileStream), so only the previous frame
// is kept in memory. Frames use one fixed global 256-colour palette: the exact map, ink and robot
// colours plus a 6x6x6 colour cube for everything else (anti-aliased edges, tints), so colours do not
// flicker between frames. Only the rectangle that changed since the previous frame is stored.

#include <cstdint>
#include <memory>

#include "discoverage/render/animation_encoder.hpp"
#include "discoverage/render/image.hpp"

namespace dc::render {

/// An exception thrown by the sink (e.g. a full disk) leaves the call that was writing — the
/// constructor, addFrame or finish — as that same exception; running out of memory throws
/// std::bad_alloc. After either, the encoder may only be destroyed.
class GifEncoder final : public AnimationEncoder {
 public:
  /// Starts a looping animation of width x height px (> 0, <= 65535) and writes the header to `sink`.
  GifEncoder(int width, int height, Sink sink);
  ~GifEncoder() override;

  /// Encodes one frame shown for `delay_cs` centiseconds (1..65535). Contract: same size as the
  /// animation, finish() not yet called.
  void addFrame(const Raster& frame, int delay_cs) override;
  /// Writes the trailer. Further addFrame calls are contract violations.
  void finish() override;
  int frameCount() const override { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

/// Palette index the encoder uses for an 0xRRGGBB colour (exact for the colours of colours.hpp and
/// robotColour, nearest cube entry otherwise); exposed for tests.
int gifPaletteIndex(std::uint32_t rgb);
/// The palette entry `index` (0..255) as 0xRRGGBB.
std::uint32_t gifPaletteColour(int index);

}  // namespace dc::render
