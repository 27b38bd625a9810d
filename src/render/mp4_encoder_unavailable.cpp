// The MP4 encoder of a build without FFmpeg's libraries (see src/render/CMakeLists.txt): callers
// ask mp4Available() first, so constructing it is a contract violation.
#include "discoverage/render/mp4_encoder.hpp"

#include <cstdio>
#include <cstdlib>

namespace dc::render {

bool mp4Available() { return false; }

struct Mp4Encoder::Impl {
  std::string codec_name;
};

Mp4Encoder::Mp4Encoder(int, int, Sink) {
  std::fprintf(stderr, "Mp4Encoder: this build has no FFmpeg libraries (check mp4Available())\n");
  std::abort();
}
Mp4Encoder::~Mp4Encoder() = default;
void Mp4Encoder::addFrame(const Raster&, int) { std::abort(); }
void Mp4Encoder::finish() { std::abort(); }
const std::string& Mp4Encoder::codecName() const { return impl_->codec_name; }

}  // namespace dc::render
