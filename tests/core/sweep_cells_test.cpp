// The direction field's internal grid views (src/core/sweep_cells.hpp) against naive references.
#include "sweep_cells.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dc::detail {
namespace {

// Random blocking (about `density`) and owners in [0, sources) on the free cells.
void randomCells(int w, int h, double density, int sources, unsigned seed,
                 Grid<std::uint8_t>& blocking, Grid<std::int16_t>& owner) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution blocked(density);
  std::uniform_int_distribution<int> source(-1, sources - 1);
  blocking.reset(w, h, 0);
  owner.reset(w, h, -1);
  for (int i = 0; i < blocking.size(); ++i) {
    blocking[i] = blocked(rng) ? 1 : 0;
    if (!blocking[i]) owner[i] = static_cast<std::int16_t>(source(rng));
  }
}

TEST(SweepCells, TransposedCodesAndMergeEqualNaiveTransposes) {
  // Sizes with and without whole 16 x 16 tiles.
  const int sizes[][2] = {{16, 16}, {37, 53}, {64, 48}, {1, 40}, {130, 17}};
  unsigned seed = 1;
  for (const auto& size : sizes) {
    const int w = size[0], h = size[1];
    Grid<std::uint8_t> blocking;
    Grid<std::int16_t> owner;
    randomCells(w, h, 0.2, static_cast<int>(TransposedCodes::kMaxSources), seed++, blocking, owner);
    Grid<std::uint8_t> codes_t;
    transposeCodes(blocking, owner, codes_t);
    ASSERT_EQ(codes_t.width(), h);
    ASSERT_EQ(codes_t.height(), w);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int want = blocking.at(x, y) ? TransposedCodes::kBlockingCode : owner.at(x, y) + 1;
        ASSERT_EQ(codes_t.at(y, x), want) << w << "x" << h << " cell " << x << "," << y;
      }

    Grid<std::uint8_t> visible_t(h, w, 0), visible(w, h, 0), expected(w, h, 0);
    std::mt19937 rng(seed++);
    for (auto& v : visible_t) v = rng() % 3 == 0;
    for (auto& v : visible) v = rng() % 3 == 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) expected.at(x, y) = visible.at(x, y) | visible_t.at(y, x);
    mergeTransposed(visible_t, visible);
    for (int i = 0; i < visible.size(); ++i) ASSERT_EQ(visible[i], expected[i]) << w << "x" << h;
  }
}

// The reference: the run ends in front of its first blocking cell; every owned cell before
// that is marked.
template <class Cells>
int naiveRun(const Cells& cells, std::uint8_t* vis, std::ptrdiff_t first, std::ptrdiff_t step,
             int count, std::int32_t source, bool& owned) {
  int length = 0;
  while (length < count && !cells.blocks(first + step * length)) ++length;
  for (std::ptrdiff_t idx = first, end = first + step * length; idx != end; idx += step) {
    if (!cells.owned(idx, source)) continue;
    vis[idx] = 1;
    owned = true;
  }
  return length;
}

TEST(SweepCells, OwnedRunsEqualTheCellByCellReference) {
  std::mt19937 rng(7);
  const int n = 400;
  for (int trial = 0; trial < 300; ++trial) {
    Grid<std::uint8_t> blocking;
    Grid<std::int16_t> owner;
    // Sparse blocking, so that long runs take the grouped tests; a few sources share the runs.
    randomCells(n, 1, trial % 3 == 0 ? 0.0 : 0.01 * (trial % 7), 1 + trial % 4, 100u + trial,
                blocking, owner);
    Grid<std::uint8_t> codes_t;
    transposeCodes(blocking, owner, codes_t);  // a 1 x n grid: the same cells in the same order
    const DirectCells direct{blocking.data(), owner.data()};
    const TransposedCodes codes{codes_t.data()};
    const std::ptrdiff_t step = trial % 2 == 0 ? 1 : -1;
    std::uniform_int_distribution<int> pick(0, n - 1);
    const std::ptrdiff_t first = pick(rng);
    const int room = step > 0 ? n - static_cast<int>(first) : static_cast<int>(first) + 1;
    const int count = std::uniform_int_distribution<int>(0, room)(rng);
    const auto source = static_cast<std::int32_t>(trial % 4);

    std::vector<std::uint8_t> start(n);
    for (auto& v : start) v = rng() % 5 == 0;
    auto check = [&](const auto& cells, const char* what) {
      std::vector<std::uint8_t> got = start, want = start;
      bool got_owned = false, want_owned = false;
      const int passed = cells.markOwnedRun(got.data(), first, step, count, source, got_owned);
      const int expected = naiveRun(cells, want.data(), first, step, count, source, want_owned);
      ASSERT_EQ(passed, expected) << what << " trial " << trial;
      ASSERT_EQ(got_owned, want_owned) << what << " trial " << trial;
      ASSERT_EQ(got, want) << what << " trial " << trial;
    };
    check(direct, "direct");
    check(codes, "codes");

    if (room >= 8) {
      bool clear = true;
      for (int i = 0; i < 8; ++i) clear = clear && !blocking[static_cast<int>(first + step * i)];
      EXPECT_EQ(direct.groupClear(first, step), clear) << "trial " << trial;
      EXPECT_EQ(codes.groupClear(first, step), clear) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace dc::detail
