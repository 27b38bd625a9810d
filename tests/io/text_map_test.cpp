#include "discoverage/io/text_map.hpp"

#include <gtest/gtest.h>

#include <random>

#include "discoverage/io/map_writer.hpp"
#include "io_test_util.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

using test::expectInputError;

TEST(TextMap, ParsesHeaderCommentsAndRows) {
  const TruthMap m = parseTextMap(
      "; a comment\n"
      "resolution: 0.1\n"
      "origin: -1.5 +2\n"
      "\n"
      "###~\n"
      "; comments may sit between rows\n"
      "#..~\r\n"
      "####   \n"
      "\n",
      "t.txt");
  EXPECT_EQ(m.geometry, (GridGeometry{4, 3, 0.1, {-1.5, 2.0}}));
  EXPECT_EQ(m.cells, test::drawTruth({"###~", "#..~", "####"}, 0.1).cells);
  EXPECT_EQ(m.cells.at(1, 1), Truth::Free);     // row "#..~" is the middle one
  EXPECT_EQ(m.cells.at(3, 2), Truth::Void);     // top row is the highest y
  EXPECT_EQ(m.cells.at(0, 0), Truth::Obstacle);
}

TEST(TextMap, SizeCheckSeesTheSizeBeforeTheGridIsBuilt) {
  std::int64_t seen_w = 0, seen_h = 0;
  const TruthMap m = parseTextMap("...\n.#.\n", "t.txt", [&](std::int64_t w, std::int64_t h) {
    seen_w = w;
    seen_h = h;
  });
  EXPECT_EQ(m.cells.width(), 3);
  EXPECT_EQ(seen_w, 3);
  EXPECT_EQ(seen_h, 2);
  EXPECT_THROW(parseTextMap("..\n", "t.txt",
                            [](std::int64_t, std::int64_t) { throw InputError("b", "refused"); }),
               InputError);
}

TEST(TextMap, DefaultsWithoutHeader) {
  const TruthMap m = parseTextMap("..\n.#\n", "d.txt");
  EXPECT_EQ(m.geometry, (GridGeometry{2, 2, 1.0, {0.0, 0.0}}));
  EXPECT_EQ(m.cells.at(1, 0), Truth::Obstacle);
  EXPECT_EQ(m.cells.at(1, 1), Truth::Free);
}

TEST(TextMap, RoundTripRandomMaps) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> size_d(1, 17), cell_d(0, 2);
  std::uniform_real_distribution<double> res_d(0.01, 2.0), org_d(-100.0, 100.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int w = size_d(rng), h = size_d(rng);
    TruthMap m{GridGeometry{w, h, res_d(rng), {org_d(rng), org_d(rng)}}, Grid<Truth>(w, h)};
    for (Truth& t : m.cells) t = static_cast<Truth>(cell_d(rng));
    const TruthMap back = parseTextMap(formatTextMap(m), "rt.txt");
    EXPECT_EQ(back.geometry, m.geometry);
    EXPECT_EQ(back.cells, m.cells);
  }
}

TEST(TextMap, SaveLoadRoundTrip) {
  test::ScratchDir dir;
  TruthMap m = test::drawTruth({"~###", "#..#", "####"}, 0.05);
  m.geometry.origin = {0.1, -0.2};
  saveTextMap(m, dir / "m.txt");
  const TruthMap back = loadTextMapFile(dir / "m.txt");
  EXPECT_EQ(back.geometry, m.geometry);
  EXPECT_EQ(back.cells, m.cells);
}

TEST(TextMap, ErrorsNameLineAndColumn) {
  auto parse = [](std::string text) { return [text] { parseTextMap(text, "bad.txt"); }; };
  expectInputError(parse("###\n#.x\n"), {"bad.txt:2:3", "unexpected character 'x'"});
  expectInputError(parse("; c\n###\n#..#\n"),
                   {"bad.txt:3", "row has 4 cells, expected 3", "line 2"});
  expectInputError(parse("resolutoin: 0.1\n#\n"), {"bad.txt:1", "unknown header key 'resolutoin'"});
  expectInputError(parse("resolution: -1\n#\n"), {"bad.txt:1", "'resolution' must be a number from 1e-06 to 1e+06"});
  expectInputError(parse("resolution: 1e300\n#\n"), {"bad.txt:1", "'resolution' must be a number from 1e-06"});
  expectInputError(parse("origin: 1e308 0\n#\n"), {"bad.txt:1", "'origin' must be two numbers 'x y' [m] within 1e9 m"});
  expectInputError(parse("resolution: abc\n#\n"), {"bad.txt:1", "abc"});
  expectInputError(parse("origin: 1\n#\n"), {"bad.txt:1", "'origin' must be two numbers"});
  expectInputError(parse("origin: 1 2 3\n#\n"), {"bad.txt:1", "'origin'"});
  expectInputError(parse("resolution: 1\nresolution: 2\n#\n"), {"bad.txt:2", "duplicate"});
  expectInputError(parse("#\nresolution: 1\n"), {"bad.txt:2", "header line after"});
  expectInputError(parse("#\n\n#\n"), {"bad.txt:3", "blank line inside"});
  expectInputError(parse("; only a comment\n"), {"bad.txt", "no map rows"});
  expectInputError(parse("resolution 0.1\n#\n"), {"bad.txt:1", "key: value"});
  expectInputError(parse(" ##\n"), {"bad.txt:1:1", "unexpected character ' '"});
}

TEST(TextMap, FileWrapperNamesFile) {
  test::ScratchDir dir;
  expectInputError([&] { loadTextMapFile(dir / "none.txt"); },
                   {(dir / "none.txt").string(), "does not exist"});
  test::writeFile(dir / "bad.txt", std::string_view("#.\n#\n"));
  expectInputError([&] { loadTextMapFile(dir / "bad.txt"); },
                   {(dir / "bad.txt").string() + ":2", "expected 2"});
}

}  // namespace
}  // namespace dc::io
