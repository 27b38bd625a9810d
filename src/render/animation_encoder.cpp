// The one place that maps an animation's file name to its encoder.
#include "discoverage/render/animation_encoder.hpp"

#include <cassert>
#include <string>
#include <utility>

#include "discoverage/render/gif_encoder.hpp"
#include "discoverage/render/mp4_encoder.hpp"

namespace dc::render {
namespace {

// ASCII case folding: file names are bytes, and the locale must not change which ones are accepted.
bool endsWithIgnoringCase(std::string_view name, std::string_view suffix) {
  if (name.size() < suffix.size()) return false;
  const std::string_view tail = name.substr(name.size() - suffix.size());
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char c = tail[i] >= 'A' && tail[i] <= 'Z' ? static_cast<char>(tail[i] - 'A' + 'a') : tail[i];
    if (c != suffix[i]) return false;
  }
  return true;
}

}  // namespace

std::string_view extension(AnimationFormat format) {
  switch (format) {
    case AnimationFormat::Gif: return "gif";
    case AnimationFormat::Mp4: return "mp4";
  }
  return "gif";
}

Result<AnimationFormat> animationFormatOf(std::string_view file_name) {
  // A bare ".gif" has a stem of nothing: not a file name to write.
  auto named = [&](std::string_view suffix) {
    return file_name.size() > suffix.size() && endsWithIgnoringCase(file_name, suffix);
  };
  if (named(".gif")) return AnimationFormat::Gif;
  if (named(".mp4")) {
    if (!mp4Available())
      return Error{"animation",
                   "this build has no MP4 support (it was configured without FFmpeg's libraries, Debian: "
                   "libavcodec-dev libavformat-dev libswscale-dev, or with DISCOVERAGE_MP4=OFF); write a .gif "
                   "instead, or install them and configure again"};
    return AnimationFormat::Mp4;
  }
  return Error{"animation", "expected a file name ending in .gif or .mp4, got '" + std::string(file_name) + "'"};
}

std::unique_ptr<AnimationEncoder> makeAnimationEncoder(AnimationFormat format, int width, int height,
                                                       AnimationEncoder::Sink sink) {
  switch (format) {
    case AnimationFormat::Gif: return std::make_unique<GifEncoder>(width, height, std::move(sink));
    case AnimationFormat::Mp4:
      assert(mp4Available());
      return std::make_unique<Mp4Encoder>(width, height, std::move(sink));
  }
  assert(false && "not an AnimationFormat");
  return nullptr;
}

}  // namespace dc::render
