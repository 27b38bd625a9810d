#include "discoverage/sim/explorable.hpp"

#include <algorithm>
#include <vector>

#include "discoverage/core/belief_map.hpp"

namespace dc {

Grid<std::uint8_t> configurationSpace(const TruthMap& truth, double robot_radius) {
  const GridGeometry& geo = truth.geometry;
  const int w = geo.width, h = geo.height;
  Grid<std::uint8_t> out(w, h, 0);
  for (int i = 0; i < out.size(); ++i) out[i] = truth.cells[i] == Truth::Free;
  if (robot_radius <= 0.0) return out;
  const std::vector<Cell> disk = diskOffsets(robot_radius, geo.resolution);
  // The nearest cell outside the map lies straight across the nearest edge, and the offset (d, 0)
  // is in the disk whenever any offset of length >= d is.
  int reach = 0;
  for (const Cell d : disk) reach = std::max(reach, d.x);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (std::min({x + 1, y + 1, w - x, h - y}) <= reach) out.at(x, y) = 0;
  // The nearest blocker of a cell has a free 4-neighbour (its neighbour toward that cell is
  // nearer, so not a blocker): only such boundary blockers need to stamp their disk.
  auto freeAt = [&](int x, int y) {
    return truth.cells.contains(x, y) && truth.cells.at(x, y) == Truth::Free;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (truth.cells.at(x, y) == Truth::Free) continue;
      if (!freeAt(x + 1, y) && !freeAt(x - 1, y) && !freeAt(x, y + 1) && !freeAt(x, y - 1)) continue;
      for (const Cell d : disk)
        if (out.contains(x + d.x, y + d.y)) out.at(x + d.x, y + d.y) = 0;
    }
  return out;
}

Grid<std::uint8_t> connectedCells(const Grid<std::uint8_t>& mask, const GridGeometry& geometry,
                                  std::span<const Vec2> starts) {
  Grid<std::uint8_t> out(mask.width(), mask.height(), 0);
  std::vector<int> stack;
  for (const Vec2 p : starts) {
    const Cell c = geometry.cellAt(p);
    if (!geometry.contains(c) || !mask.at(c) || out.at(c)) continue;
    out.at(c) = 1;
    stack.push_back(mask.index(c));
    while (!stack.empty()) {
      const Cell q = mask.cellOf(stack.back());
      stack.pop_back();
      const Cell nb[4] = {{q.x + 1, q.y}, {q.x - 1, q.y}, {q.x, q.y + 1}, {q.x, q.y - 1}};
      for (const Cell n : nb) {
        if (!mask.contains(n) || !mask.at(n) || out.at(n)) continue;
        out.at(n) = 1;
        stack.push_back(mask.index(n));
      }
    }
  }
  return out;
}

Grid<std::uint8_t> explorableCells(const TruthMap& truth, std::span<const Vec2> starts,
                                   double robot_radius) {
  const GridGeometry& geo = truth.geometry;
  const Grid<std::uint8_t> reach =
      connectedCells(configurationSpace(truth, robot_radius), geo, starts);
  Grid<std::uint8_t> out = reach;
  auto freeAt = [&](int x, int y) {
    return truth.cells.contains(x, y) && truth.cells.at(x, y) == Truth::Free;
  };
  auto inReach = [&](int x, int y) { return reach.contains(x, y) && reach.at(x, y) != 0; };
  for (int y = 0; y < geo.height; ++y)
    for (int x = 0; x < geo.width; ++x) {
      if (out.at(x, y) || !freeAt(x, y)) continue;
      bool seen = inReach(x + 1, y) || inReach(x - 1, y) || inReach(x, y + 1) || inReach(x, y - 1);
      // A diagonal neighbour counts when a cell beside the step is free (BeliefMap's frontier
      // rule: with both beside cells known obstacles the cell is no frontier's business).
      for (int dy = -1; dy <= 1 && !seen; dy += 2)
        for (int dx = -1; dx <= 1 && !seen; dx += 2)
          seen = inReach(x + dx, y + dy) && (freeAt(x + dx, y) || freeAt(x, y + dy));
      out.at(x, y) = seen ? 1 : 0;
    }
  return out;
}

}  // namespace dc
