#include "discoverage/core/cell_positions.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace dc {
namespace {

TEST(CellPositions, EmptyFindsNothing) {
  const CellPositions p;
  EXPECT_EQ(p.find(0), -1);
  EXPECT_EQ(p.size(), 0u);
  EXPECT_EQ(p.memoryBytes(), 0u);
}

TEST(CellPositions, SetReplacesAndEraseRemoves) {
  CellPositions p;
  p.set(7, 0);
  p.set(9, 1);
  p.set(7, 5);
  EXPECT_EQ(p.find(7), 5);
  EXPECT_EQ(p.find(9), 1);
  EXPECT_EQ(p.size(), 2u);
  p.erase(7);
  EXPECT_EQ(p.find(7), -1);
  EXPECT_EQ(p.find(9), 1);
  EXPECT_EQ(p.size(), 1u);
}

// Random sets and erases over a few cells (many collisions, long probe runs wrapping around the
// table) and over a large range, checked against std::map after every call.
TEST(CellPositions, MatchesMapOnSeededRandomCalls) {
  for (const int range : {40, 1 << 22}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(range));
    CellPositions p;
    std::map<int, int> ref;
    std::size_t most = 0;
    for (int step = 0; step < 20000; ++step) {
      const int cell = static_cast<int>(rng() % static_cast<std::uint64_t>(range));
      const bool erase = rng() % 3 == 0 && ref.count(cell) == 1;
      if (erase) {
        p.erase(cell);
        ref.erase(cell);
      } else {
        const int pos = static_cast<int>(rng() % 1000);
        p.set(cell, pos);
        ref[cell] = pos;
      }
      most = std::max(most, ref.size());
      ASSERT_EQ(p.size(), ref.size());
      for (int probe = 0; probe < 4; ++probe) {
        const int c = probe == 0 ? cell : static_cast<int>(rng() % static_cast<std::uint64_t>(range));
        const auto it = ref.find(c);
        ASSERT_EQ(p.find(c), it == ref.end() ? -1 : it->second) << "step " << step << " cell " << c;
      }
    }
    for (const auto& [cell, pos] : ref) ASSERT_EQ(p.find(cell), pos);
    EXPECT_EQ(p.memoryBytes(), CellPositions::estimateMemoryBytes(most));
  }
}

}  // namespace
}  // namespace dc
