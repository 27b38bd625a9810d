#include "discoverage/core/cell_bits.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dc {
namespace {

TEST(CellBits, HoldsExactlyTheMasksCells) {
  std::mt19937 rng(5);
  for (const auto& [w, h] : {std::pair{1, 1}, {7, 9}, {64, 1}, {65, 3}, {130, 70}}) {
    for (const double share : {0.0, 0.3, 1.0}) {
      Grid<std::uint8_t> mask(w, h, 0);
      std::bernoulli_distribution in(share);
      int expected = 0;
      for (int i = 0; i < mask.size(); ++i) {
        mask[i] = in(rng) ? static_cast<std::uint8_t>(1 + rng() % 255) : 0;
        expected += mask[i] != 0;
      }
      const CellBits bits(mask);
      ASSERT_EQ(bits.size(), mask.size());
      EXPECT_EQ(bits.count(), expected) << w << "x" << h << " share " << share;
      for (int i = 0; i < mask.size(); ++i) ASSERT_EQ(bits[i], mask[i] != 0) << "cell " << i;
      const Grid<std::uint8_t> back = bits.toGrid();
      ASSERT_EQ(back.width(), w);
      ASSERT_EQ(back.height(), h);
      for (int i = 0; i < mask.size(); ++i) ASSERT_EQ(back[i], mask[i] != 0 ? 1 : 0);
      EXPECT_LE(bits.capacityBytes(), (static_cast<std::size_t>(mask.size()) + 63) / 64 * 8);
    }
  }
}

}  // namespace
}  // namespace dc
