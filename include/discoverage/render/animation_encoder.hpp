#pragma once
// One interface over the animation encoders (GifEncoder, Mp4Encoder), so that a caller chooses the
// format once, from the file name, and then only adds frames:
//
//   Result<AnimationFormat> format = animationFormatOf("run.mp4");   // error: unknown / no FFmpeg
//   std::unique_ptr<AnimationEncoder> enc = makeAnimationEncoder(format.value(), w, h, sink);
//   enc->addFrame(frame, 5); ... enc->finish();
//
// The render layer opens no files: the encoders give their bytes to a caller-supplied sink (e.g.
// a lambda writing into a dc::io::AtomicFileStream), GIF as frames are added, MP4 at finish().

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>

#include "discoverage/core/result.hpp"
#include "discoverage/render/image.hpp"

namespace dc::render {

enum class AnimationFormat : std::uint8_t {
  Gif,  ///< looping GIF, 256 fixed colours, streamed to the sink (GifEncoder)
  Mp4,  ///< H.264 or MPEG-4 video, handed to the sink at finish(); needs mp4Available() (Mp4Encoder)
};

/// File name extension without the dot: "gif", "mp4".
std::string_view extension(AnimationFormat format);

/// The format a file name asks for by its extension, ignoring case (".gif", ".GIF", ".mp4").
/// Errors (where = "animation"): another or no extension ("expected a file name ending in .gif or
/// .mp4, got 'NAME'"), or .mp4 in a build without FFmpeg's libraries (the message says so and
/// suggests .gif).
Result<AnimationFormat> animationFormatOf(std::string_view file_name);

/// An animation being encoded: frames in, the file's bytes out to the sink given at construction.
/// An exception thrown by the sink leaves the call that was writing as that same exception;
/// running out of memory throws std::bad_alloc. After either, the encoder may only be destroyed.
class AnimationEncoder {
 public:
  using Sink = std::function<void(std::span<const std::uint8_t>)>;

  virtual ~AnimationEncoder() = default;
  /// Encodes one frame shown for `delay_cs` centiseconds (1..65535). Contract: the animation's
  /// size, finish() not yet called.
  virtual void addFrame(const Raster& frame, int delay_cs) = 0;
  /// Completes the file (GIF trailer, MP4 index) and gives the sink what is left of it. Further
  /// addFrame calls are contract violations.
  virtual void finish() = 0;
  /// Frames added so far.
  virtual int frameCount() const = 0;

 protected:
  AnimationEncoder() = default;
  AnimationEncoder(const AnimationEncoder&) = delete;
  AnimationEncoder& operator=(const AnimationEncoder&) = delete;
};

/// An encoder of `format` for frames of width x height px (> 0; GIF: <= 65535). Contract: `format`
/// is one animationFormatOf returned (Mp4 only when mp4Available()).
std::unique_ptr<AnimationEncoder> makeAnimationEncoder(AnimationFormat format, int width, int height,
                                                       AnimationEncoder::Sink sink);

}  // namespace dc::render
