// Seeded mutation tests: every decoder either succeeds or throws InputError on damaged input,
// never crashes or reads out of bounds (run under ASan/UBSan in the asan preset).

#include <gtest/gtest.h>

#include <random>

#include "discoverage/io/map_writer.hpp"
#include "discoverage/io/pgm.hpp"
#include "discoverage/io/png.hpp"
#include "discoverage/io/ros_map.hpp"
#include "discoverage/io/text_map.hpp"
#include "io_test_util.hpp"
#include "png_test_util.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

template <class Decode>
void mutateAndDecode(const std::vector<std::uint8_t>& seed_input, Decode decode,
                     std::uint32_t seed, int trials) {
  std::mt19937 rng(seed);
  int failures = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::uint8_t> bytes = seed_input;
    const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int e = 0; e < edits && !bytes.empty(); ++e) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng);
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0: bytes[at] = static_cast<std::uint8_t>(rng()); break;
        case 1: bytes.resize(at); break;
        default: bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                              static_cast<std::uint8_t>(rng()));
      }
    }
    try {
      decode(bytes);
    } catch (const InputError&) {
      ++failures;
    }
  }
  EXPECT_GT(failures, 0);  // the mutations do reach the error paths
}

TEST(Robustness, DamagedPgm) {
  const auto pgm = encodePgm(truthMapToImage(test::drawTruth({"###", "#.~", "###"})));
  mutateAndDecode(pgm, [](const auto& b) { decodePgm(b, "m.pgm"); }, 1, 400);
  const auto p2 = test::bytesOf("P2\n# c\n3 2\n15\n0 12 15\n15 15 0\n");
  mutateAndDecode(p2, [](const auto& b) { decodePgm(b, "m.pgm"); }, 2, 400);
}

TEST(Robustness, DamagedYamlAndText) {
  const auto yaml = test::bytesOf(
      "image: map.pgm\nresolution: 0.05\norigin: [-1.5, 2.25, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n");
  mutateAndDecode(yaml, [](const auto& b) {
    parseRosMapYaml(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()), "m.yaml");
  }, 3, 400);
  const auto text = test::bytesOf("resolution: 0.1\norigin: 1 2\n###\n#.~\n###\n");
  mutateAndDecode(text, [](const auto& b) {
    parseTextMap(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()), "m.txt");
  }, 4, 400);
}

TEST(Robustness, DamagedPng) {
  test::PngSpec s = test::spec(4, 3, PNG_COLOR_TYPE_PALETTE, 8, {0, 1, 2, 1, 0, 1, 2, 1, 0, 0, 0, 2});
  s.palette = {{0, 0, 0}, {255, 255, 255}, {205, 205, 205}};
  s.trns = {255, 128};
  const auto png = test::encodePng(s);
  ASSERT_TRUE(isPng(png));
  mutateAndDecode(png, [](const auto& b) { decodePng(b, "m.png"); }, 5, 400);
}

}  // namespace
}  // namespace dc::io
