#pragma once
// Checks shared by the simulation tests: seeded random walled maps and "never crosses a wall".

#include <gtest/gtest.h>

#include <string>

#include "discoverage/core/line_of_sight.hpp"
#include "discoverage/core/sensor.hpp"
#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace dc::test {

/// w x h cells of 0.1 m at origin (-1, 0.5) m: obstacles with probability `density`, seeded, and
/// a wall all round.
inline TruthMap randomWalledTruth(int w, int h, double density, unsigned seed) {
  TruthMap t{GridGeometry{w, h, 0.1, {-1.0, 0.5}}, Grid<Truth>(w, h, Truth::Free)};
  const auto m = randomMask(w, h, density, seed);
  for (int i = 0; i < m.size(); ++i) t.cells[i] = m[i] ? Truth::Obstacle : Truth::Free;
  for (int x = 0; x < w; ++x) t.cells.at(x, 0) = t.cells.at(x, h - 1) = Truth::Obstacle;
  for (int y = 0; y < h; ++y) t.cells.at(0, y) = t.cells.at(w - 1, y) = Truth::Obstacle;
  return t;
}

/// Every recorded position of `sim` lies on a free truth cell and every step between two
/// iterations is a clear segment on the truth.
inline void expectNeverCrossesAWall(const TruthMap& truth, const Simulation& sim, const std::string& what) {
  const Grid<std::uint8_t> blocking = blockingMask(truth);
  const std::size_t n = sim.robots().size();
  const auto& t = sim.trajectory();
  for (std::size_t k = n; k < t.size(); ++k) {
    const Vec2 a = t[k - n].position, b = t[k].position;
    ASSERT_EQ(truth.cells.at(truth.geometry.cellAt(b)), Truth::Free) << what << " state " << k;
    ASSERT_TRUE(segmentClear(blocking, truth.geometry, a, b)) << what << " state " << k;
  }
}

}  // namespace dc::test
