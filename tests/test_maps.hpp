#pragma once
// Helpers shared by the tests: tiny hand-drawn grids and seeded random maps.

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/grid.hpp"

namespace dc::test {

/// Builds a blocking mask from rows drawn top row first: '#' blocks, anything else is free.
inline Grid<std::uint8_t> drawMask(const std::vector<std::string_view>& rows_top_first) {
  const int h = static_cast<int>(rows_top_first.size());
  const int w = h ? static_cast<int>(rows_top_first[0].size()) : 0;
  Grid<std::uint8_t> g(w, h, 0);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) g.at(x, h - 1 - r) = rows_top_first[r][x] == '#' ? 1 : 0;
  return g;
}

/// Builds a truth map from rows drawn top row first: '#' obstacle, '~' void, else free.
inline TruthMap drawTruth(const std::vector<std::string_view>& rows_top_first,
                          double resolution = 1.0) {
  const int h = static_cast<int>(rows_top_first.size());
  const int w = h ? static_cast<int>(rows_top_first[0].size()) : 0;
  TruthMap m{GridGeometry{w, h, resolution, {0.0, 0.0}}, Grid<Truth>(w, h, Truth::Free)};
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows_top_first[r][x];
      m.cells.at(x, h - 1 - r) = c == '#' ? Truth::Obstacle : (c == '~' ? Truth::Void : Truth::Free);
    }
  return m;
}

/// Three rooms joined by doors and a corridor, 30 x 12 cells of 0.1 m, walls all round (the
/// simulation and controller tests run whole explorations on it).
inline TruthMap roomsMap() {
  return test::drawTruth(
      {
          "##############################",
          "#........#..........#........#",
          "#........#..........#........#",
          "#........#....##....#........#",
          "#....................#.......#",
          "#........#..........##.......#",
          "####.#####.........##........#",
          "#........#..........#........#",
          "#........####.#######........#",
          "#............................#",
          "#........#..........#........#",
          "##############################",
      },
      0.1);
}

/// Random blocking mask: each cell blocks with probability `density`, seeded.
inline Grid<std::uint8_t> randomMask(int w, int h, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution block(density);
  Grid<std::uint8_t> g(w, h, 0);
  for (auto& c : g) c = block(rng) ? 1 : 0;
  return g;
}

/// 1 where `mask` is 0 and the other way round (blocking <-> traversable).
inline Grid<std::uint8_t> invertMask(const Grid<std::uint8_t>& mask) {
  Grid<std::uint8_t> out(mask.width(), mask.height(), 0);
  for (int i = 0; i < mask.size(); ++i) out[i] = mask[i] ? 0 : 1;
  return out;
}

/// `count` uniformly random points [m] on cells with traversable != 0 (at least one must exist).
inline std::vector<Vec2> randomFreePoints(const Grid<std::uint8_t>& traversable,
                                          const GridGeometry& geo, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(0.0, geo.widthMetres()), uy(0.0, geo.heightMetres());
  std::vector<Vec2> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec2 p{geo.origin.x + ux(rng), geo.origin.y + uy(rng)};
    if (geo.containsPoint(p) && traversable.at(geo.cellAt(p))) out.push_back(p);
  }
  return out;
}

}  // namespace dc::test
