#include "discoverage/io/ros_map.hpp"

#include <gtest/gtest.h>

#include "discoverage/io/map_writer.hpp"
#include "discoverage/io/pgm.hpp"
#include "io_test_util.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

using test::expectInputError;

constexpr std::string_view kYaml =
    "image: map.pgm\nresolution: 0.05\norigin: [-1.5, 2.25, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

RosMapMetadata meta(RosMapMode mode = RosMapMode::Trinary, bool negate = false) {
  RosMapMetadata m;
  m.mode = mode;
  m.negate = negate;
  return m;
}

Truth gray(std::uint8_t v, const RosMapMetadata& m) { return classifyRosPixel(&v, 1, m); }

TEST(RosYaml, ParsesAllKeys) {
  const RosMapMetadata m = parseRosMapYaml(kYaml, "m.yaml");
  EXPECT_EQ(m.image, "map.pgm");
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_EQ(m.origin, (Vec2{-1.5, 2.25}));
  EXPECT_FALSE(m.negate);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.196);
  EXPECT_EQ(m.mode, RosMapMode::Trinary);
}

TEST(RosYaml, AcceptsNegateSpellingsAndModes) {
  for (const char* n : {"1", "true", "True"}) {
    std::string y(kYaml);
    y.replace(y.find("negate: 0"), 9, std::string("negate: ") + n);
    EXPECT_TRUE(parseRosMapYaml(y, "n.yaml").negate) << n;
  }
  for (auto [text, mode] : {std::pair{"trinary", RosMapMode::Trinary},
                            std::pair{"scale", RosMapMode::Scale},
                            std::pair{"raw", RosMapMode::Raw}}) {
    const RosMapMetadata m = parseRosMapYaml(std::string(kYaml) + "mode: " + text + "\n", "m.yaml");
    EXPECT_EQ(m.mode, mode);
    EXPECT_EQ(toString(m.mode), text);
  }
}

TEST(RosYaml, FormatParsesBack) {
  RosMapMetadata m = meta(RosMapMode::Scale, true);
  m.image = "dir with space/map: 1.png";
  m.resolution = 0.1;
  m.origin = {-0.30000000000000004, 1e-7};
  m.occupied_thresh = 0.7;
  m.free_thresh = 0.1;
  EXPECT_EQ(parseRosMapYaml(formatRosMapYaml(m), "f.yaml"), m);
}

std::string replaceLine(std::string_view key, std::string_view line) {
  std::string y(kYaml);
  const std::size_t at = y.find(std::string(key) + ":");
  const std::size_t end = y.find('\n', at);
  y.replace(at, end - at, line);
  return y;
}

TEST(RosYaml, ErrorsNameFileKeyAndLine) {
  auto parse = [](const std::string& y) { return [y] { parseRosMapYaml(y, "bad.yaml"); }; };
  expectInputError(parse(replaceLine("resolution", "resolutoin: 0.05")),
                   {"bad.yaml:2", "unknown key 'resolutoin'", "did you mean 'resolution'"});
  expectInputError(parse(replaceLine("resolution", "resolution: -0.05")),
                   {"bad.yaml:2", "'resolution' must be from 1e-06 to 1e+06 [m per pixel]"});
  expectInputError(parse(replaceLine("resolution", "resolution: 0")),
                   {"bad.yaml:2", "'resolution' must be from 1e-06 to 1e+06"});
  expectInputError(parse(replaceLine("resolution", "resolution: 1e-300")),
                   {"bad.yaml:2", "'resolution' must be from 1e-06 to 1e+06"});
  expectInputError(parse(replaceLine("resolution", "resolution: 1e300")),
                   {"bad.yaml:2", "'resolution' must be from 1e-06 to 1e+06"});
  expectInputError(parse(replaceLine("origin", "origin: [1e308, 1e308, 0]")),
                   {"bad.yaml:", "'origin' must lie within 1e9 m of (0, 0)"});
  expectInputError(parse(replaceLine("resolution", "resolution: fine")),
                   {"bad.yaml:2", "'resolution' must be a finite number", "fine"});
  expectInputError(parse(replaceLine("resolution", "resolution: .inf")),
                   {"bad.yaml:2", "finite number"});
  expectInputError(parse(replaceLine("origin", "origin: [1, 2, 0.5]")),
                   {"bad.yaml:3", "yaw must be 0", "conventions"});
  expectInputError(parse(replaceLine("origin", "origin: [1, 2]")),
                   {"bad.yaml:3", "[x, y, yaw]"});
  expectInputError(parse(replaceLine("negate", "negate: 2")), {"bad.yaml:4", "'negate' must be"});
  expectInputError(parse(replaceLine("occupied_thresh", "occupied_thresh: 1.5")),
                   {"bad.yaml:5", "'occupied_thresh' must be in [0, 1]"});
  expectInputError(parse(replaceLine("free_thresh", "free_thresh: -0.1")),
                   {"bad.yaml:6", "'free_thresh' must be in [0, 1]"});
  expectInputError(parse(replaceLine("free_thresh", "free_thresh: 0.65")),
                   {"bad.yaml:6", "must be smaller than 'occupied_thresh'"});
  expectInputError(parse(std::string(kYaml) + "mode: ternary\n"),
                   {"bad.yaml:7", "'mode' must be trinary, scale or raw"});
  expectInputError(parse(std::string(kYaml) + "negate: 1\n"), {"bad.yaml:7", "duplicate key"});
  expectInputError(parse(replaceLine("image", "image: \"\"")), {"bad.yaml:1", "'image'"});
  expectInputError(parse(replaceLine("free_thresh", "")), {"bad.yaml", "missing required key 'free_thresh'"});
  expectInputError(parse("[1, 2]"), {"bad.yaml", "expected a YAML mapping"});
  expectInputError(parse(""), {"bad.yaml", "expected a YAML mapping"});
}

TEST(RosYaml, SyntaxErrorHasOneBasedLine) {
  const std::string y = "image: map.pgm\nresolution: 0.05\norigin: [1, 2, 0\nnegate: 0\n";
  const std::string what = expectInputError([&] { parseRosMapYaml(y, "syn.yaml"); },
                                            {"syn.yaml:", "YAML syntax error"});
  try {
    parseRosMapYaml(y, "syn.yaml");
  } catch (const InputError& e) {
    EXPECT_GE(e.line(), 3);  // yaml-cpp notices the unclosed list at or after line 3
    EXPECT_EQ(e.file(), "syn.yaml");
  }
}

TEST(RosPixels, TrinaryThresholdsFollowMapServer) {
  const RosMapMetadata m = meta();
  EXPECT_EQ(gray(0, m), Truth::Obstacle);
  EXPECT_EQ(gray(254, m), Truth::Free);
  EXPECT_EQ(gray(255, m), Truth::Free);
  EXPECT_EQ(gray(205, m), Truth::Void);  // p = 50/255 = 0.19608 > free_thresh 0.196
  EXPECT_EQ(gray(206, m), Truth::Free);  // p = 49/255 = 0.19216
  EXPECT_EQ(gray(89, m), Truth::Obstacle);  // p = 166/255 = 0.651
  EXPECT_EQ(gray(90, m), Truth::Void);      // p = 165/255 = 0.647
  // Strict comparisons: p exactly on a threshold is neither free nor occupied.
  RosMapMetadata exact = m;
  exact.free_thresh = 0.2;  // v = 204 gives p = 51/255 = 0.2
  exact.occupied_thresh = 0.8;  // v = 51 gives p = 0.8
  EXPECT_EQ(gray(204, exact), Truth::Void);
  EXPECT_EQ(gray(51, exact), Truth::Void);
  EXPECT_EQ(gray(205, exact), Truth::Free);
  EXPECT_EQ(gray(50, exact), Truth::Obstacle);
}

TEST(RosPixels, NegateSwapsBlackAndWhite) {
  const RosMapMetadata m = meta(RosMapMode::Trinary, true);
  EXPECT_EQ(gray(0, m), Truth::Free);
  EXPECT_EQ(gray(255, m), Truth::Obstacle);
  EXPECT_EQ(gray(50, m), Truth::Void);  // p = 50/255, just above free_thresh
  EXPECT_EQ(gray(49, m), Truth::Free);
  const RosMapMetadata s = meta(RosMapMode::Scale, true);
  EXPECT_EQ(gray(0, s), Truth::Free);
  EXPECT_EQ(gray(255, s), Truth::Obstacle);
}

TEST(RosPixels, ColourChannelsAreAveraged) {
  const RosMapMetadata m = meta();
  const std::uint8_t dark[3] = {0, 0, 255};       // mean 85 -> p = 0.667 > 0.65
  const std::uint8_t mid[3] = {0, 255, 255};      // mean 170 -> p = 0.333
  const std::uint8_t light[3] = {255, 255, 240};  // mean 250 -> free
  EXPECT_EQ(classifyRosPixel(dark, 3, m), Truth::Obstacle);
  EXPECT_EQ(classifyRosPixel(mid, 3, m), Truth::Void);
  EXPECT_EQ(classifyRosPixel(light, 3, m), Truth::Free);
}

TEST(RosPixels, AlphaInTrinaryIsAveragedInScaleIsUnknown) {
  const std::uint8_t opaque_black[4] = {0, 0, 0, 255};   // trinary mean 63.75 -> p = 0.75
  const std::uint8_t clear_white[4] = {255, 255, 255, 0};  // trinary mean 191.25 -> p = 0.25
  const std::uint8_t clear_black_ga[2] = {0, 0};           // mean (0*3 + 0) / 4 = 0 -> occupied
  const std::uint8_t half_white_ga[2] = {255, 128};        // mean 223.25 -> p = 0.1245 -> free
  const RosMapMetadata t = meta(RosMapMode::Trinary);
  EXPECT_EQ(classifyRosPixel(opaque_black, 4, t), Truth::Obstacle);
  EXPECT_EQ(classifyRosPixel(clear_white, 4, t), Truth::Void);
  EXPECT_EQ(classifyRosPixel(clear_black_ga, 2, t), Truth::Obstacle);
  EXPECT_EQ(classifyRosPixel(half_white_ga, 2, t), Truth::Free);

  const RosMapMetadata s = meta(RosMapMode::Scale);
  EXPECT_EQ(classifyRosPixel(opaque_black, 4, s), Truth::Obstacle);  // alpha not averaged
  EXPECT_EQ(classifyRosPixel(clear_white, 4, s), Truth::Void);
  EXPECT_EQ(classifyRosPixel(half_white_ga, 2, s), Truth::Void);  // any transparency
  const std::uint8_t opaque_white_ga[2] = {255, 255};
  EXPECT_EQ(classifyRosPixel(opaque_white_ga, 2, s), Truth::Free);
  EXPECT_EQ(gray(205, s), Truth::Void);  // between thresholds
}

TEST(RosPixels, RawUsesValuesAsPercent) {
  const RosMapMetadata r = meta(RosMapMode::Raw);
  EXPECT_EQ(gray(0, r), Truth::Free);
  EXPECT_EQ(gray(100, r), Truth::Obstacle);
  EXPECT_EQ(gray(101, r), Truth::Void);
  EXPECT_EQ(gray(255, r), Truth::Void);
  EXPECT_EQ(gray(19, r), Truth::Free);      // 0.19 < 0.196
  EXPECT_EQ(gray(20, r), Truth::Void);      // between the thresholds
  EXPECT_EQ(gray(66, r), Truth::Obstacle);  // 0.66 > 0.65
  EXPECT_EQ(gray(0, meta(RosMapMode::Raw, true)), Truth::Free);  // negate is ignored
  const std::uint8_t rgb[3] = {99, 100, 102};  // mean 100.33 rounds to 100
  EXPECT_EQ(classifyRosPixel(rgb, 3, r), Truth::Obstacle);
  const std::uint8_t alpha[2] = {0, 0};  // alpha ignored in raw mode
  EXPECT_EQ(classifyRosPixel(alpha, 2, r), Truth::Free);
}

TEST(RosMap, ImageTopRowIsHighestY) {
  // 2 x 3 image: top row black, middle row gray 205, bottom row white.
  const Image8 img{2, 3, 1, {0, 0, 205, 205, 254, 254}};
  RosMapMetadata m = meta();
  m.resolution = 0.5;
  m.origin = {1.0, -1.0};
  const TruthMap map = rosImageToTruthMap(img, m);
  EXPECT_EQ(map.geometry, (GridGeometry{2, 3, 0.5, {1.0, -1.0}}));
  EXPECT_EQ(map.cells.at(0, 2), Truth::Obstacle);
  EXPECT_EQ(map.cells.at(1, 1), Truth::Void);
  EXPECT_EQ(map.cells.at(0, 0), Truth::Free);
  EXPECT_EQ(map.geometry.cellAt({1.2, -0.8}), (Cell{0, 0}));
}

TEST(RosMap, SaveLoadRoundTripWithOriginAndWorldCells) {
  test::ScratchDir dir;
  TruthMap map = test::drawTruth({"#####~",
                                  "#..#.~",
                                  "#....#",
                                  "######"},
                                 0.1);
  map.geometry.origin = {-3.7, 12.3};
  saveRosMap(map, dir / "saved.yaml");
  ASSERT_TRUE(std::filesystem::exists(dir / "saved.pgm"));
  const RosMap loaded = loadRosMapFile(dir / "saved.yaml");
  EXPECT_EQ(loaded.map.geometry, map.geometry);
  EXPECT_EQ(loaded.map.cells, map.cells);
  EXPECT_EQ(loaded.metadata.image, "saved.pgm");
  EXPECT_EQ(loaded.image_path, dir / "saved.pgm");
  const Image8 img = loadPgmFile(dir / "saved.pgm");
  EXPECT_EQ(img.at(0, 0), kPgmOccupied);
  EXPECT_EQ(img.at(5, 0), kPgmUnknown);
  EXPECT_EQ(img.at(1, 1), kPgmFree);
  for (int i = 0; i < loaded.map.geometry.cellCount(); ++i) {
    const Cell c = loaded.map.geometry.cellOf(i);
    EXPECT_EQ(loaded.map.geometry.cellAt(loaded.map.geometry.cellCentre(c)), c);
  }
  // The lower-left corner of the map is the origin.
  EXPECT_EQ(loaded.map.geometry.cellAt({-3.7 + 1e-9, 12.3 + 1e-9}), (Cell{0, 0}));
}

TEST(RosMap, ImagePathRelativeOrAbsolute) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir / "maps" / "img");
  test::writeFile(dir / "maps" / "img" / "m.pgm", encodePgm(Image8{1, 1, 1, {0}}));
  std::string y = replaceLine("image", "image: img/m.pgm");
  test::writeFile(dir / "maps" / "rel.yaml", y);
  EXPECT_EQ(loadRosMapFile(dir / "maps" / "rel.yaml").map.cells.at(0, 0), Truth::Obstacle);
  y = replaceLine("image", "image: " + (dir / "maps" / "img" / "m.pgm").string());
  test::writeFile(dir / "abs.yaml", y);
  EXPECT_EQ(loadRosMapFile(dir / "abs.yaml").map.cells.at(0, 0), Truth::Obstacle);
}

TEST(RosMap, MissingImageNamesYamlAndImage) {
  test::ScratchDir dir;
  test::writeFile(dir / "m.yaml", kYaml);
  expectInputError([&] { loadRosMapFile(dir / "m.yaml"); },
                   {(dir / "m.yaml").string(), "map.pgm", "does not exist"});
  expectInputError([&] { loadRosMapFile(dir / "nope.yaml"); },
                   {(dir / "nope.yaml").string(), "does not exist"});
}

TEST(RosMap, BadImageNamesImageFile) {
  test::ScratchDir dir;
  test::writeFile(dir / "m.yaml", kYaml);
  test::writeFile(dir / "map.pgm", std::string_view("P5\n4 4\n255\n\x01"));
  expectInputError([&] { loadRosMapFile(dir / "m.yaml"); },
                   {(dir / "map.pgm").string(), "truncated pixel data"});
  test::writeFile(dir / "map.pgm", std::string_view("JFIF"));
  expectInputError([&] { loadRosMapFile(dir / "m.yaml"); },
                   {(dir / "map.pgm").string(), "unsupported image format"});
}

TEST(RosMap, LoadsCheckedInP2Map) {
  const RosMap m = loadRosMapFile(test::ioTestData() / "tiny.yaml");
  // tiny.pgm (P2, maxval 15, top row first): "#~." / "..#"
  EXPECT_EQ(m.map.geometry, (GridGeometry{3, 2, 0.25, {1.0, -0.5}}));
  EXPECT_EQ(m.map.cells, test::drawTruth({"#~.", "..#"}, 0.25).cells);
}

}  // namespace
}  // namespace dc::io
