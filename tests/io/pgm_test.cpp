#include "discoverage/io/pgm.hpp"

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace dc::io {
namespace {

using test::bytesOf;
using test::expectInputError;

std::vector<std::uint8_t> p5(std::string_view header, std::vector<std::uint8_t> data) {
  std::vector<std::uint8_t> out = bytesOf(header);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

TEST(Pgm, DecodesBinaryWithComments) {
  const auto bytes = p5("P5\n# made by hand\n3 # width\n2\n# maxval next\n255\n",
                        {0, 128, 255, 254, 205, 1});
  const Image8 img = decodePgm(bytes, "a.pgm");
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  EXPECT_EQ(img.channels, 1);
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0, 128, 255, 254, 205, 1}));
  EXPECT_EQ(img.at(0, 1), 254);  // row 1 is the second row from the top
}

TEST(Pgm, DecodesAsciiAndRescalesMaxval) {
  const Image8 img = decodePgm(bytesOf("P2\n# comment\n2 2\n15\n0 15\n# mid\n7\n8\n"), "b.pgm");
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 2);
  // v * 255 / 15 rounded: 0, 255, 119, 136.
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0, 255, 119, 136}));
}

TEST(Pgm, BinaryRescalesMaxval) {
  const Image8 img = decodePgm(p5("P5 2 1 1\n", {0, 1}), "c.pgm");
  EXPECT_EQ(img.pixels, (std::vector<std::uint8_t>{0, 255}));
}

TEST(Pgm, EncodeDecodeRoundTrip) {
  Image8 img{4, 3, 1, {}};
  for (int i = 0; i < 12; ++i) img.pixels.push_back(static_cast<std::uint8_t>(i * 21));
  EXPECT_EQ(decodePgm(encodePgm(img), "rt.pgm"), img);
}

TEST(Pgm, RejectsBadMagic) {
  expectInputError([] { decodePgm(bytesOf("P6\n1 1\n255\nabc"), "colour.ppm"); },
                   {"colour.ppm", "bad PGM magic", "P5"});
  expectInputError([] { decodePgm(bytesOf(""), "empty.pgm"); }, {"empty.pgm", "magic"});
}

TEST(Pgm, RejectsTruncatedPixelData) {
  expectInputError([] { decodePgm(p5("P5\n4 4\n255\n", {1, 2, 3}), "short.pgm"); },
                   {"short.pgm", "truncated pixel data", "16 bytes", "has 3"});
  expectInputError([] { decodePgm(bytesOf("P2\n2 2\n255\n1 2\n3\n"), "short2.pgm"); },
                   {"short2.pgm:6", "truncated pixel data", "found 3"});
  expectInputError([] { decodePgm(bytesOf("P5\n4 4\n255"), "nohdr.pgm"); },
                   {"nohdr.pgm", "truncated"});
}

TEST(Pgm, RejectsSizeMismatch) {
  expectInputError([] { decodePgm(p5("P5\n2 1\n255\n", {1, 2, 3}), "long.pgm"); },
                   {"long.pgm", "longer than", "width/height mismatch"});
  expectInputError([] { decodePgm(bytesOf("P2\n1 1\n255\n1 2\n"), "long2.pgm"); },
                   {"long2.pgm:4", "more pixel values", "mismatch"});
}

TEST(Pgm, RejectsMaxvalOutOfRange) {
  expectInputError([] { decodePgm(bytesOf("P5\n1 1\n65535\n\x01\x02"), "deep.pgm"); },
                   {"deep.pgm:3", "maxval 65535 out of range"});
  expectInputError([] { decodePgm(bytesOf("P5\n1 1\n0\n\x01"), "zero.pgm"); },
                   {"zero.pgm:3", "maxval 0"});
  expectInputError([] { decodePgm(bytesOf("P2\n1 1\n10\n11\n"), "over.pgm"); },
                   {"over.pgm:4", "exceeds maxval 10"});
  expectInputError([] { decodePgm(p5("P5\n2 1\n100\n", {5, 101}), "over5.pgm"); },
                   {"over5.pgm", "row 1, column 2", "exceeds maxval 100"});
}

TEST(Pgm, RejectsMalformedHeaderFields) {
  expectInputError([] { decodePgm(bytesOf("P5\n10x10\n255\n"), "x.pgm"); },
                   {"x.pgm:2", "whitespace after width"});
  expectInputError([] { decodePgm(bytesOf("P5\n# c\n-1 10\n255\n"), "neg.pgm"); },
                   {"neg.pgm:3", "expected width"});
  expectInputError([] { decodePgm(bytesOf("P5\n0 10\n255\n"), "zero.pgm"); },
                   {"zero.pgm", "at least 1"});
  expectInputError([] { decodePgm(bytesOf("P2 1 1 255 abc"), "nan.pgm"); },
                   {"nan.pgm:1", "expected pixel value"});
}

TEST(Pgm, SizeCheckSeesTheDeclaredSizeBeforeThePixels) {
  std::int64_t seen = 0;
  // No pixel data at all: the check's error comes first.
  expectInputError(
      [&] {
        decodePgm(bytesOf("P5\n16384 16384\n255\n"), "bomb.pgm", [&](std::int64_t w, std::int64_t h) {
          seen = w * h;
          throw InputError("budget", "too large for the budget");
        });
      },
      {"too large for the budget"});
  EXPECT_EQ(seen, std::int64_t{1} << 28);
}

TEST(Pgm, RejectsHugeDeclaredSizeBeforeAllocating) {
  expectInputError([] { decodePgm(bytesOf("P5\n100000 100000\n255\n"), "huge.pgm"); },
                   {"huge.pgm:2", "100000 x 100000", "exceeds the limit"});
  expectInputError([] { decodePgm(bytesOf("P5\n99999999999999999999 1\n255\n"), "big.pgm"); },
                   {"big.pgm:2", "width is too large"});
}

TEST(Pgm, FileWrapperNamesMissingFile) {
  test::ScratchDir dir;
  const auto path = dir / "missing.pgm";
  expectInputError([&] { loadPgmFile(path); }, {path.string(), "does not exist"});
  test::writeFile(dir / "ok.pgm", p5("P5 1 1 255 ", {7}));
  EXPECT_EQ(loadPgmFile(dir / "ok.pgm").pixels, (std::vector<std::uint8_t>{7}));
}

}  // namespace
}  // namespace dc::io
