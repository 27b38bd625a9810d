#include "discoverage/sim/map_generators.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

namespace dc {
namespace {

// Integers from the engine's raw output only (the std distributions differ across libraries).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  /// Uniform in [lo, hi] (lo <= hi); the modulo bias is negligible for these small ranges.
  int between(int lo, int hi) {
    assert(lo <= hi);
    return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool coin() { return (rng_() >> 63) != 0; }

 private:
  std::mt19937_64 rng_;
};

class Canvas {
 public:
  Canvas(int w, int h) : cells_(w, h, Truth::Free) {
    for (int x = 0; x < w; ++x) wall(x, 0), wall(x, h - 1);
    for (int y = 0; y < h; ++y) wall(0, y), wall(w - 1, y);
  }
  int w() const { return cells_.width(); }
  int h() const { return cells_.height(); }
  void wall(int x, int y) { set(x, y, Truth::Obstacle); }
  void open(int x, int y) {
    // The border stays closed.
    if (x > 0 && y > 0 && x < w() - 1 && y < h() - 1) set(x, y, Truth::Free);
  }
  void set(int x, int y, Truth t) {
    if (cells_.contains(x, y)) cells_.at(x, y) = t;
  }
  /// Rectangle [x0, x1] x [y0, y1] (inclusive, either order).
  void fill(int x0, int y0, int x1, int y1, Truth t) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) {
        if (t == Truth::Free)
          open(x, y);
        else
          set(x, y, t);
      }
  }
  Grid<Truth>& cells() { return cells_; }

 private:
  Grid<Truth> cells_;
};

// A line of cells along `axis` (0: x varies, 1: y varies) at fixed coordinate `at`, thickness
// `thick` cells, from `from` to `to`, broken into dashes of 2-8 cells by gaps of 1-2 cells.
void dashedLine(Canvas& c, Draw& d, int axis, int at, int thick, int from, int to) {
  int s = from + d.between(0, 3);
  while (s <= to) {
    const int len = d.between(2, 8);
    for (int k = s; k < std::min(s + len, to + 1); ++k)
      for (int t = 0; t < thick; ++t) axis == 0 ? c.wall(k, at + t) : c.wall(at + t, k);
    s += len + d.between(1, 2);
  }
}

void dashedWalls(Canvas& c, Draw& d) {
  const int count = d.between(2, 4);
  for (int i = 0; i < count; ++i) {
    const int axis = d.between(0, 1);
    const int span = axis == 0 ? c.h() : c.w();
    const int length = axis == 0 ? c.w() : c.h();
    dashedLine(c, d, axis, d.between(4, span - 5), 1, 1, length - 2);
  }
}

// Strips with gaps every 3-12 cells; `at` the first row of the strip.
void shelfRow(Canvas& c, Draw& d, int y, int thick, int x0, int x1) {
  int x = x0;
  while (x <= x1) {
    const int len = d.between(3, 12);
    c.fill(x, y, std::min(x + len - 1, x1), y + thick - 1, Truth::Obstacle);
    x += len + d.between(1, 2);
  }
}

void shelving(Canvas& c, Draw& d) {
  int y = d.between(2, 4);
  while (true) {
    const int thick = d.between(1, 2);
    if (y + thick > c.h() - 3) break;
    // Rows end 1-3 cells short of the side walls (an end aisle) or touch them.
    const int x0 = d.coin() ? 1 : d.between(2, 4);
    const int x1 = d.coin() ? c.w() - 2 : c.w() - d.between(3, 5);
    shelfRow(c, d, y, thick, x0, x1);
    y += thick + d.between(2, 5);
  }
}

void pinholes(Canvas& c, Draw& d) {
  const int nx = d.between(2, 3), ny = d.between(2, 3);
  const int thick = d.between(1, 2);
  std::vector<int> xs{0}, ys{0};  // wall positions (first cell of each wall)
  for (int i = 1; i < nx; ++i) xs.push_back(i * (c.w() - 1) / nx + d.between(-2, 2));
  for (int i = 1; i < ny; ++i) ys.push_back(i * (c.h() - 1) / ny + d.between(-2, 2));
  xs.push_back(c.w() - 1);
  ys.push_back(c.h() - 1);
  for (int i = 1; i < nx; ++i) c.fill(xs[i], 1, xs[i] + thick - 1, c.h() - 2, Truth::Obstacle);
  for (int j = 1; j < ny; ++j) c.fill(1, ys[j], c.w() - 2, ys[j] + thick - 1, Truth::Obstacle);
  // One hole per wall piece between two rooms, away from the rooms' corners.
  auto lowEnd = [&](const std::vector<int>& v, int k) { return v[k] + (k == 0 ? 1 : thick); };
  for (int i = 1; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int lo = lowEnd(ys, j) + 1, hi = ys[j + 1] - 2;
      const int y = d.between(lo, std::max(lo, hi));
      c.fill(xs[i], y, xs[i] + thick - 1, y, Truth::Free);
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int lo = lowEnd(xs, i) + 1, hi = xs[i + 1] - 2;
      const int x = d.between(lo, std::max(lo, hi));
      c.fill(x, ys[j], x, ys[j] + thick - 1, Truth::Free);
    }
}

// Teeth standing on row `base` and growing in direction `dir` (+1 up, -1 down), between x0 and x1.
void teeth(Canvas& c, Draw& d, int base, int dir, int x0, int x1, int max_len) {
  int x = x0 + d.between(1, 2);
  while (x <= x1) {
    const int width = d.between(1, 2);
    const int len = d.between(2, std::max(2, max_len));
    c.fill(x, base + dir, std::min(x + width - 1, x1), base + dir * len, Truth::Obstacle);
    x += width + d.between(1, 2);
  }
}

void comb(Canvas& c, Draw& d) {
  const int spine = c.h() / 2 + d.between(-3, 3);
  const int room = std::min(spine, c.h() - 1 - spine);
  const int max_len = std::min(10, room / 2 - 1);
  c.fill(1, spine, c.w() - 2, spine, Truth::Obstacle);
  teeth(c, d, 0, +1, 1, c.w() - 2, max_len);
  teeth(c, d, spine, -1, 1, c.w() - 2, max_len);
  teeth(c, d, spine, +1, 1, c.w() - 2, max_len);
  teeth(c, d, c.h() - 1, -1, 1, c.w() - 2, max_len);
  // The spine's gap, with the teeth next to it cleared so that it opens into both halves.
  const int g = d.between(3, c.w() - 6), width = d.between(1, 2);
  c.fill(g, spine - max_len, g + width - 1, spine + max_len, Truth::Free);
}

// A 4-connected staircase from (x0, y0) to (x1, y1): the cells a segment between the two points
// passes, with a horizontal step taken before each vertical one (no diagonal-only contacts).
std::vector<Cell> staircase(int x0, int y0, int x1, int y1) {
  std::vector<Cell> out;
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
  int x = x0, y = y0, ix = 0, iy = 0;
  out.push_back({x, y});
  while (ix < dx || iy < dy) {
    // Step along the axis whose next crossing comes first (cross-multiplied to stay in integers).
    if ((1 + 2 * ix) * dy < (1 + 2 * iy) * dx) {
      x += sx;
      ++ix;
    } else {
      y += sy;
      ++iy;
    }
    out.push_back({x, y});
  }
  return out;
}

void diagonalSlits(Canvas& c, Draw& d) {
  const int count = d.between(2, 3);
  // All walls run across the map the same way, each within its own band, so they never cross and
  // the slits connect every region.
  const bool across_x = d.coin();
  const int span = across_x ? c.h() : c.w();
  for (int i = 0; i < count; ++i) {
    const int lo = 2 + i * (span - 4) / count, hi = 1 + (i + 1) * (span - 4) / count;
    const int a = d.between(lo, hi), b = d.between(lo, hi);
    const std::vector<Cell> line = across_x ? staircase(0, a, c.w() - 1, b)
                                            : staircase(a, 0, b, c.h() - 1);
    for (const Cell p : line) c.wall(p.x, p.y);
    const int slits = d.between(1, 2);
    const int n = static_cast<int>(line.size());
    for (int s = 0; s < slits; ++s) {
      const int at = d.between(n / 8, n - n / 8 - 4);
      const int len = d.between(2, 3);
      for (int k = at; k < at + len; ++k) c.open(line[k].x, line[k].y);
    }
  }
}

// Fills every free region but the largest (4-connected) with obstacle.
void keepLargestRegion(Grid<Truth>& cells) {
  Grid<std::int32_t> label(cells.width(), cells.height(), -1);
  std::vector<int> sizes, stack;
  for (int s = 0; s < cells.size(); ++s) {
    if (cells[s] != Truth::Free || label[s] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    int size = 0;
    label[s] = id;
    stack.push_back(s);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const Cell p = cells.cellOf(i);
      for (const Cell n : {Cell{p.x + 1, p.y}, Cell{p.x - 1, p.y}, Cell{p.x, p.y + 1}, Cell{p.x, p.y - 1}}) {
        if (!cells.contains(n) || cells.at(n) != Truth::Free || label.at(n) >= 0) continue;
        label.at(n) = id;
        stack.push_back(cells.index(n));
      }
    }
    sizes.push_back(size);
  }
  if (sizes.empty()) return;
  const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (int i = 0; i < cells.size(); ++i)
    if (cells[i] == Truth::Free && label[i] != keep) cells[i] = Truth::Obstacle;
}

}  // namespace

TruthMap generateHardMap(const HardMapParams& params) {
  assert(params.width >= 16 && params.height >= 16 && params.resolution > 0.0);
  Canvas c(params.width, params.height);
  // Each kind draws from its own stream, so one seed gives unrelated maps of different kinds.
  Draw d(params.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(params.kind) + 1);
  switch (params.kind) {
    case HardMapKind::DashedWalls: dashedWalls(c, d); break;
    case HardMapKind::Shelving: shelving(c, d); break;
    case HardMapKind::Pinholes: pinholes(c, d); break;
    case HardMapKind::Comb: comb(c, d); break;
    case HardMapKind::DiagonalSlits: diagonalSlits(c, d); break;
  }
  keepLargestRegion(c.cells());
  return TruthMap{GridGeometry{params.width, params.height, params.resolution, params.origin},
                  std::move(c.cells())};
}

}  // namespace dc
