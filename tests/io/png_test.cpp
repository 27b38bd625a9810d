#include "discoverage/io/png.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include "io_test_util.hpp"
#include "png_test_util.hpp"

namespace dc::io {
namespace {

using test::expectInputError;

using test::encodePng;
using test::PngSpec;
using test::spec;

TEST(Png, DecodesGray8) {
  const auto bytes = encodePng(spec(3, 2, PNG_COLOR_TYPE_GRAY, 8, {0, 100, 255, 254, 205, 1}));
  ASSERT_TRUE(isPng(bytes));
  const Image8 img = decodePng(bytes, "g.png");
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.channels, 1);
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0, 100, 255, 254, 205, 1}));
}

TEST(Png, DecodesGrayAlphaRgbRgba) {
  const Image8 ga = decodePng(encodePng(spec(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {10, 255, 20, 0})),
                              "ga.png");
  EXPECT_EQ(ga.channels, 2);
  EXPECT_EQ(ga.pixels, (std::vector<std::uint8_t>{10, 255, 20, 0}));
  const Image8 rgb = decodePng(encodePng(spec(1, 2, PNG_COLOR_TYPE_RGB, 8, {1, 2, 3, 4, 5, 6})),
                               "rgb.png");
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.pixels, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6}));
  const Image8 rgba =
      decodePng(encodePng(spec(1, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, {9, 8, 7, 128})), "rgba.png");
  EXPECT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba.pixels, (std::vector<std::uint8_t>{9, 8, 7, 128}));
}

TEST(Png, ExpandsPaletteAndTransparency) {
  PngSpec s = spec(3, 1, PNG_COLOR_TYPE_PALETTE, 8, {0, 1, 2});
  s.palette = {{0, 0, 0}, {255, 255, 255}, {10, 20, 30}};
  const Image8 rgb = decodePng(encodePng(s), "pal.png");
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.pixels, (std::vector<std::uint8_t>{0, 0, 0, 255, 255, 255, 10, 20, 30}));
  s.trns = {255, 0};  // entry 2 has no tRNS entry and stays opaque
  const Image8 rgba = decodePng(encodePng(s), "pal_a.png");
  EXPECT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba.pixels,
            (std::vector<std::uint8_t>{0, 0, 0, 255, 255, 255, 255, 0, 10, 20, 30, 255}));
}

TEST(Png, ScalesSixteenBitAndExpandsLowBitGray) {
  // 16-bit big-endian samples 0x0000, 0xFFFF, 0x8080.
  const Image8 g16 = decodePng(
      encodePng(spec(3, 1, PNG_COLOR_TYPE_GRAY, 16, {0x00, 0x00, 0xff, 0xff, 0x80, 0x80})), "g16.png");
  EXPECT_EQ(g16.pixels, (std::vector<std::uint8_t>{0, 255, 128}));
  // 1-bit gray: 0b10100000 -> white, black, white, black.
  const Image8 g1 = decodePng(encodePng(spec(4, 1, PNG_COLOR_TYPE_GRAY, 1, {0xa0})), "g1.png");
  EXPECT_EQ(g1.pixels, (std::vector<std::uint8_t>{255, 0, 255, 0}));
}

TEST(Png, DecodesInterlaced) {
  PngSpec s = spec(9, 9, PNG_COLOR_TYPE_GRAY, 8, {});
  for (int i = 0; i < 81; ++i) s.data.push_back(static_cast<std::uint8_t>(i * 3));
  s.interlaced = true;
  EXPECT_EQ(decodePng(encodePng(s), "i.png").pixels, s.data);
}

TEST(Png, RejectsCorruptAndTruncatedData) {
  auto bytes = encodePng(spec(4, 4, PNG_COLOR_TYPE_GRAY, 8, std::vector<std::uint8_t>(16, 7)));
  expectInputError([&] { decodePng(std::span(bytes).first(bytes.size() / 2), "half.png"); },
                   {"half.png", "invalid PNG"});
  auto corrupt = bytes;
  corrupt[28] ^= 0x01;  // IHDR interlace byte: the CRC no longer matches
  expectInputError([&] { decodePng(corrupt, "crc.png"); }, {"crc.png", "invalid PNG"});
  expectInputError([] { decodePng(test::bytesOf("GIF89a...."), "x.gif"); },
                   {"x.gif", "not a PNG"});
}

TEST(Png, RejectsHugeDeclaredSize) {
  // A valid-looking header for 20000 x 20000 pixels, then nothing.
  const auto small = encodePng(spec(1, 1, PNG_COLOR_TYPE_GRAY, 8, {0}));
  std::vector<std::uint8_t> bytes(small.begin(), small.begin() + 33);  // signature + IHDR
  const std::uint32_t size = 20000;
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < 4; ++b)
      bytes[16 + 4 * k + b] = static_cast<std::uint8_t>(size >> (24 - 8 * b));
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, bytes.data() + 12, 17));
  for (int b = 0; b < 4; ++b) bytes[29 + b] = static_cast<std::uint8_t>(crc >> (24 - 8 * b));
  expectInputError([&] { decodePng(bytes, "huge.png"); },
                   {"huge.png", "20000 x 20000", "exceeds the limit"});
}

TEST(Png, SizeCheckRefusesFromTheHeaderBeforeDecoding) {
  // 16384 x 16384 pixels (the cell limit exactly) in the header, a wrong IHDR CRC and no image
  // data: libpng would call that invalid, so the check's own error shows nothing was decoded.
  const auto small = encodePng(spec(1, 1, PNG_COLOR_TYPE_GRAY, 8, {0}));
  std::vector<std::uint8_t> bytes(small.begin(), small.begin() + 33);
  const std::uint32_t size = 16384;
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < 4; ++b)
      bytes[16 + 4 * k + b] = static_cast<std::uint8_t>(size >> (24 - 8 * b));
  std::int64_t seen_w = 0, seen_h = 0;
  const SizeCheck refuse = [&](std::int64_t w, std::int64_t h) {
    seen_w = w;
    seen_h = h;
    throw InputError("budget", "too large for the budget");
  };
  expectInputError([&] { decodePng(bytes, "bomb.png", refuse); }, {"too large for the budget"});
  EXPECT_EQ(seen_w, 16384);
  EXPECT_EQ(seen_h, 16384);
  // A check that accepts changes nothing.
  const auto ok = encodePng(spec(2, 3, PNG_COLOR_TYPE_GRAY, 8, std::vector<std::uint8_t>(6, 9)));
  const Image8 image = decodePng(ok, "ok.png", [&](std::int64_t w, std::int64_t h) {
    seen_w = w;
    seen_h = h;
  });
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(seen_w, 2);
  EXPECT_EQ(seen_h, 3);
}

}  // namespace
}  // namespace dc::io
