#include <gtest/gtest.h>

#include <stdexcept>

#include "discoverage/core/sensor.hpp"
#include "discoverage/render/figures.hpp"
#include "discoverage/render/gif_encoder.hpp"
#include "discoverage/render/map_picture.hpp"
#include "image_checks.hpp"
#include "test_maps.hpp"

namespace dc::render {
namespace {

TEST(StarTransform, RendersBothPanelsOfAnLShapedRoom) {
  const TruthMap truth = test::drawTruth(
      {
          "############",
          "#..........#",
          "#..........#",
          "#######....#",
          "#######....#",
          "#..........#",
          "############",
      },
      0.1);
  BeliefMap belief(truth.geometry);
  for (int i = 0; i < truth.cells.size(); ++i)
    belief.observe(i, truth.cells[i] == Truth::Free ? Knowledge::Free : Knowledge::Obstacle);
  const std::vector<Vec2> p = {{0.15, 0.15}};
  GeodesicField field;
  GeodesicScratch gs;
  computeGeodesicField(belief.traversable(), truth.geometry, p, DistanceMode::Octile, field, gs);
  Grid<std::uint8_t> blocking(12, 7);
  for (int i = 0; i < blocking.size(); ++i) blocking[i] = belief.traversable()[i] ? 0 : 1;
  DirectionField dirs;
  DirectionScratch ds;
  computeDirectionField(blocking, truth.geometry, p, field, dirs, ds);
  // "Frontier" cells for the picture: the upper corridor, hidden behind the wall.
  std::vector<int> q;
  for (int x = 1; x < 11; ++x) q.push_back(truth.geometry.index({x, 5}));
  StarScene s;
  s.belief = &belief;
  s.field = &field;
  s.directions = &dirs;
  s.robot = p[0];
  s.frontier = q;
  const EncodedImage png = renderStarTransform(s, ImageFormat::Png, 900);
  ASSERT_TRUE(test::isPng(png.bytes));
  EXPECT_EQ(test::pngSize(png.bytes).first, 900);
  EXPECT_EQ(png.bytes, renderStarTransform(s, ImageFormat::Png, 900).bytes);
  EXPECT_EQ(test::text(renderStarTransform(s, ImageFormat::Svg, 900).bytes).find("width=\"900px\"") !=
                std::string::npos,
            true);
}

TEST(Gif, StreamsValidFramesWithAFixedPalette) {
  EXPECT_EQ(gifPaletteColour(gifPaletteIndex(colours::kFrontier)), colours::kFrontier);
  EXPECT_EQ(gifPaletteColour(gifPaletteIndex(colours::kUnknown)), colours::kUnknown);
  EXPECT_EQ(gifPaletteColour(gifPaletteIndex(toHex(robotColour(3)))), toHex(robotColour(3)));
  std::vector<std::uint8_t> out;
  int chunks = 0;
  GifEncoder gif(5, 3, [&](std::span<const std::uint8_t> b) {
    out.insert(out.end(), b.begin(), b.end());
    ++chunks;
  });
  Raster frame{5, 3, std::vector<std::uint32_t>(15, 0xFFFFFFFF)};
  gif.addFrame(frame, 5);
  const std::size_t after_first = out.size();
  EXPECT_GT(after_first, 13u);  // streamed before finish()
  frame.argb[7] = 0xFF000000;
  gif.addFrame(frame, 5);
  gif.addFrame(frame, 100);  // unchanged frame
  gif.finish();
  EXPECT_EQ(gif.frameCount(), 3);
  ASSERT_GE(out.size(), 13u);
  EXPECT_EQ(std::string(out.begin(), out.begin() + 6), "GIF89a");
  EXPECT_EQ(out[6] | out[7] << 8, 5);
  EXPECT_EQ(out[8] | out[9] << 8, 3);
  EXPECT_EQ(out.back(), 0x3B);
}

struct DiskFull : std::runtime_error {
  DiskFull() : std::runtime_error("disk full") {}
};

TEST(Gif, TheSinksExceptionReachesTheCaller) {
  bool full = false;
  GifEncoder gif(4, 4, [&](std::span<const std::uint8_t>) {
    if (full) throw DiskFull();
  });
  Raster frame{4, 4, std::vector<std::uint32_t>(16, 0xFFFFFFFF)};
  gif.addFrame(frame, 5);
  full = true;
  frame.argb[5] = 0xFF000000;
  EXPECT_THROW(gif.addFrame(frame, 5), DiskFull);
}

}  // namespace
}  // namespace dc::render
