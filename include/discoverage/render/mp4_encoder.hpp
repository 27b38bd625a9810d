#pragma once
// MP4 video encoder (FFmpeg's libavcodec, libavformat and libswscale), the video sibling of
// GifEncoder behind the same AnimationEncoder interface: the same frames and delays in, an H.264
// (libx264) or, where the FFmpeg build lacks libx264, an MPEG-4 Part 2 video out, usually a tenth
// of the GIF's size on real maps.
//
// The render layer opens no files: frames are encoded as they are added into an MP4 held in
// memory (the container's index is written last and its sizes are patched by seeking, so it
// cannot stream like a GIF), and finish() hands the whole file to a caller-supplied sink (e.g.
// dc::io::AtomicFileStream). Memory: the compressed video so far plus one frame.
//
// Optional at build time: when CMake does not find the FFmpeg libraries the build still succeeds,
// mp4Available() is false and the encoder may not be constructed.

#include <memory>
#include <string>

#include "discoverage/render/animation_encoder.hpp"
#include "discoverage/render/image.hpp"

namespace dc::render {

/// Whether this build can write MP4 (FFmpeg's libraries were found when it was configured).
bool mp4Available();

/// An exception thrown by the sink leaves finish() as that same exception; running out of memory
/// throws std::bad_alloc. After either, the encoder may only be destroyed.
class Mp4Encoder final : public AnimationEncoder {
 public:
  /// A video of width x height px (> 0; odd sizes are padded by one background-coloured column or
  /// row, as the 4:2:0 colour format needs even sizes). Contract: mp4Available().
  Mp4Encoder(int width, int height, Sink sink);
  ~Mp4Encoder() override;

  /// Encodes one frame shown for `delay_cs` centiseconds (>= 1), as GifEncoder::addFrame (the
  /// video has a variable frame rate: each frame keeps its own duration). Contract: same size as
  /// the video, finish() not yet called.
  void addFrame(const Raster& frame, int delay_cs) override;
  /// Flushes the encoder, writes the container's index and gives the file to the sink. Further
  /// addFrame calls are contract violations.
  void finish() override;
  int frameCount() const override { return frames_; }
  /// The FFmpeg encoder in use ("libx264" or "mpeg4").
  const std::string& codecName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_ = 0;
};

}  // namespace dc::render
