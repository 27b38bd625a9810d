// The animation encoder chosen by file name: which names pick which format, what unknown names and
// a build without FFmpeg answer, and that a GIF made through the interface decodes (giflib) back to
// the frames that went in. The MP4 made through the interface is decoded in mp4_encoder_test.cpp.
#include "discoverage/render/animation_encoder.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "discoverage/render/colours.hpp"
#include "discoverage/render/mp4_encoder.hpp"

namespace dc::render {
namespace {

TEST(AnimationFormatOf, PicksGifByExtensionIgnoringCase) {
  for (const char* name : {"run.gif", "RUN.GIF", "a.b.Gif", "x.gif"}) {
    const Result<AnimationFormat> f = animationFormatOf(name);
    ASSERT_TRUE(f) << name << ": " << f.error().message;
    EXPECT_EQ(f.value(), AnimationFormat::Gif) << name;
  }
}

TEST(AnimationFormatOf, PicksMp4ByExtensionIgnoringCase) {
  if (!mp4Available()) GTEST_SKIP() << "this build has no MP4 support (DISCOVERAGE_MP4=OFF or no FFmpeg)";
  for (const char* name : {"run.mp4", "RUN.MP4", "clip.Mp4"}) {
    const Result<AnimationFormat> f = animationFormatOf(name);
    ASSERT_TRUE(f) << name << ": " << f.error().message;
    EXPECT_EQ(f.value(), AnimationFormat::Mp4) << name;
  }
}

TEST(AnimationFormatOf, RefusesOtherNamesSayingWhatItExpected) {
  for (const char* name : {"run.avi", "run", "run.gif.png", "rungif", ".gif", "run.gi", ""}) {
    const Result<AnimationFormat> f = animationFormatOf(name);
    ASSERT_FALSE(f) << name;
    EXPECT_EQ(f.error().where, "animation");
    EXPECT_EQ(f.error().message,
              "expected a file name ending in .gif or .mp4, got '" + std::string(name) + "'");
  }
}

TEST(AnimationFormatOf, Mp4WithoutFFmpegSaysSoAndSuggestsAGif) {
  if (mp4Available()) GTEST_SKIP() << "this build has MP4 support: nothing to refuse";
  const Result<AnimationFormat> f = animationFormatOf("run.mp4");
  ASSERT_FALSE(f);
  EXPECT_NE(f.error().message.find("this build has no MP4 support"), std::string::npos) << f.error().message;
  EXPECT_NE(f.error().message.find("write a .gif"), std::string::npos) << f.error().message;
}

TEST(AnimationFormat, ExtensionsNameTheFormatsAnimationFormatOfAccepts) {
  EXPECT_EQ(extension(AnimationFormat::Gif), "gif");
  EXPECT_EQ(extension(AnimationFormat::Mp4), "mp4");
  const Result<AnimationFormat> gif = animationFormatOf("a." + std::string(extension(AnimationFormat::Gif)));
  ASSERT_TRUE(gif);
  EXPECT_EQ(gif.value(), AnimationFormat::Gif);
}

// Frames of a small map-coloured picture in which a robot-coloured block moves and a frontier
// cell appears: colours the GIF palette holds exactly.
std::vector<Raster> frames(int width, int height, int count) {
  std::vector<Raster> out;
  for (int k = 0; k < count; ++k) {
    Raster r{width, height, std::vector<std::uint32_t>(static_cast<std::size_t>(width) * height,
                                                         0xFF000000u | colours::kUnknown)};
    for (int y = 2; y < 5; ++y)
      for (int x = k; x < k + 3 && x < width; ++x)
        r.argb[static_cast<std::size_t>(y) * width + x] = 0xFF000000u | toHex(robotColour(k % 3));
    if (k >= 2) r.argb[static_cast<std::size_t>(height - 1) * width] = 0xFF000000u | colours::kFrontier;
    out.push_back(std::move(r));
  }
  return out;
}

struct Memory {
  const std::vector<std::uint8_t>* bytes;
  std::size_t pos = 0;
};

int readMemory(GifFileType* gif, GifByteType* buf, int size) {
  auto* m = static_cast<Memory*>(gif->UserData);
  const std::size_t n = std::min(static_cast<std::size_t>(size), m->bytes->size() - m->pos);
  std::memcpy(buf, m->bytes->data() + m->pos, n);
  m->pos += n;
  return static_cast<int>(n);
}

// Decodes a GIF with giflib and composes its frames (each one drawn over the previous, as the
// encoder's "do not dispose" asks) into full pictures of 0xFFRRGGBB, with each frame's delay.
std::vector<std::pair<Raster, int>> decodeGif(const std::vector<std::uint8_t>& bytes) {
  Memory m{&bytes};
  int err = 0;
  GifFileType* gif = DGifOpen(&m, readMemory, &err);
  EXPECT_NE(gif, nullptr) << GifErrorString(err);
  if (!gif) return {};
  EXPECT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  std::vector<std::pair<Raster, int>> out;
  Raster canvas{gif->SWidth, gif->SHeight,
                std::vector<std::uint32_t>(static_cast<std::size_t>(gif->SWidth) * gif->SHeight, 0)};
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& img = gif->SavedImages[i];
    const ColorMapObject* map = img.ImageDesc.ColorMap ? img.ImageDesc.ColorMap : gif->SColorMap;
    for (int y = 0; y < img.ImageDesc.Height; ++y)
      for (int x = 0; x < img.ImageDesc.Width; ++x) {
        const GifColorType c = map->Colors[img.RasterBits[y * img.ImageDesc.Width + x]];
        canvas.argb[static_cast<std::size_t>(img.ImageDesc.Top + y) * canvas.width + img.ImageDesc.Left + x] =
            0xFF000000u | std::uint32_t(c.Red) << 16 | std::uint32_t(c.Green) << 8 | c.Blue;
      }
    GraphicsControlBlock gcb{};
    DGifSavedExtensionToGCB(gif, i, &gcb);
    out.emplace_back(canvas, gcb.DelayTime);
  }
  DGifCloseFile(gif, &err);
  return out;
}

TEST(MakeAnimationEncoder, AGifDecodesToTheFramesThatWentIn) {
  constexpr int kWidth = 9, kHeight = 6, kFrames = 5;
  std::vector<std::uint8_t> file;
  std::unique_ptr<AnimationEncoder> enc = makeAnimationEncoder(
      animationFormatOf("run.GIF").value(), kWidth, kHeight,
      [&](std::span<const std::uint8_t> b) { file.insert(file.end(), b.begin(), b.end()); });
  const std::vector<Raster> in = frames(kWidth, kHeight, kFrames);
  for (int k = 0; k < kFrames; ++k) enc->addFrame(in[static_cast<std::size_t>(k)], k + 1 == kFrames ? 200 : 5);
  enc->finish();
  EXPECT_EQ(enc->frameCount(), kFrames);

  const std::vector<std::pair<Raster, int>> out = decodeGif(file);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const auto& [picture, delay] = out[static_cast<std::size_t>(k)];
    ASSERT_EQ(picture.width, kWidth);
    ASSERT_EQ(picture.height, kHeight);
    EXPECT_EQ(picture.argb, in[static_cast<std::size_t>(k)].argb) << "frame " << k;
    EXPECT_EQ(delay, k + 1 == kFrames ? 200 : 5) << "frame " << k;
  }
}

TEST(MakeAnimationEncoder, AnMp4IsAVideoFileGivenToTheSinkAtFinish) {
  if (!mp4Available()) GTEST_SKIP() << "this build has no MP4 support (DISCOVERAGE_MP4=OFF or no FFmpeg)";
  std::vector<std::uint8_t> file;
  std::unique_ptr<AnimationEncoder> enc =
      makeAnimationEncoder(animationFormatOf("run.mp4").value(), 16, 12,
                           [&](std::span<const std::uint8_t> b) { file.insert(file.end(), b.begin(), b.end()); });
  for (const Raster& r : frames(16, 12, 4)) enc->addFrame(r, 5);
  EXPECT_TRUE(file.empty());
  enc->finish();
  EXPECT_EQ(enc->frameCount(), 4);
  ASSERT_GT(file.size(), 8u);
  EXPECT_EQ(std::string(file.begin() + 4, file.begin() + 8), "ftyp");
}

}  // namespace
}  // namespace dc::render
