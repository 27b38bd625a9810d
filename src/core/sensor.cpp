#include "discoverage/core/sensor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "discoverage/core/line_of_sight.hpp"

namespace dc {

struct SensorScratchAccess {
  using Buffers = SensorScratch::Buffers;
  static Buffers& of(SensorScratch& s) { return s.buffers_; }
};

// How the fast kernel stays exact.
//
// Around the sensor position p (grid units), the full turn is cut into B angular bins. Every
// blocking cell S (other than p's own cell) within range is projected onto the bins:
//  * its closed angular span [lo, hi], widened by kEps, touches some bins; clear_dist[bin] is the
//    smallest distance from p to any such S's closed square;
//  * the bins lying entirely inside (lo + kEps, hi - kEps) are shadowed by S; shadow_dist[bin] is
//    the smallest distance from p to such an S's farthest corner.
// A target centre c at distance d whose direction falls in bin b is then
//  * visible when d < clear_dist[b] + 1/2 - kEps. Proof: a square S != c's cell touching [p, c] at
//    q has c's direction in its span, |p - q| >= dmin(S), and |q - c| >= 1/2 because a cell
//    centre is at least 1/2 from every point outside its own open square; so d >= dmin(S) + 1/2.
//  * hidden when d > shadow_dist[b] - 1/2 + kEps. Proof: the ray towards c crosses the interior of
//    S, entering no farther than dmax(S); c's centre is not in S, and in front of S it would be at
//    least 1/2 before the entry, so d > dmax(S) - 1/2 puts c behind S: the segment crosses S.
//  * otherwise traced with segmentClear, the reference definition.
// The margins (kEps, far above rounding) only move undecided cells to the exact fallback, so the
// result equals the reference, ties included. Positions within kGridLineMargin of a grid line
// (where squares touch p and cells outside the map matter) use the fallback for every cell.
// Directions use a pseudo-angle in [0, 4) (monotone in the true angle, and P(θ+π) = P(θ) + 2),
// which costs one division instead of an atan2.

namespace {

constexpr double kEps = 1e-8;
constexpr double kGridLineMargin = 1e-7;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Angular bins per cell of range: finer bins decide more cells near shadow edges but cost more to
// stamp; 12 per cell was the best trade-off in bench/sensing_bench.cpp (3..48 tried).
constexpr double kBinsPerRangeCell = 12.0;
constexpr int kMinBins = 64;
constexpr int kMaxBins = 1 << 16;
// Cost model of the choice between tracing every target and building the tables, in units of one
// cell stepped by segmentClear: a trace costs its length plus this overhead, stamping a blocker
// this much (bench/sensing_bench.cpp, Sense/fast/walk, where late walks have few targets).
constexpr double kTraceOverheadCells = 4.0;
constexpr double kStampCostInTraceCells = 8.0;

double pseudoAngle(double dx, double dy) {
  if (dy >= 0.0) {
    if (dx >= 0.0) return dy / (dx + dy);
    return 1.0 - dx / (dy - dx);
  }
  if (dx < 0.0) return 2.0 - dy / (-dx - dy);
  return 3.0 + dx / (dx - dy);
}

int wrapBin(int b, int bins) {
  if (b < 0) return b + bins;
  if (b >= bins) return b - bins;
  return b;
}

struct Window {
  int x0, y0, x1, y1;
};

// Cells whose square can meet the closed disk of radius rg (grid units) around pg.
// Clamped in floating point before the conversion: a range of many more cells than an int holds
// (a huge range on a fine map) must give the whole grid, not an overflow.
Window windowAround(Vec2 pg, double rg, int w, int h) {
  const auto cell = [](double v, int max) { return v <= 0.0 ? 0 : v >= max ? max : static_cast<int>(v); };
  return {cell(std::floor(pg.x - rg) - 1.0, w - 1), cell(std::floor(pg.y - rg) - 1.0, h - 1),
          cell(std::floor(pg.x + rg) + 1.0, w - 1), cell(std::floor(pg.y + rg) + 1.0, h - 1)};
}

bool observeSeen(const TruthMap& truth, int index, BeliefMap& belief) {
  return belief.observe(index, truth.cells[index] == Truth::Free ? Knowledge::Free : Knowledge::Obstacle);
}

void stampBlocker(int sx, int sy, Vec2 pg, double rg, double inv_bin_width, int bins,
                  SensorScratchAccess::Buffers& buf) {
  const double x0 = sx - pg.x;
  const double x1 = x0 + 1.0;
  const double y0 = sy - pg.y;
  const double y1 = y0 + 1.0;
  const double nx = x0 > 0.0 ? x0 : (x1 < 0.0 ? -x1 : 0.0);
  const double ny = y0 > 0.0 ? y0 : (y1 < 0.0 ? -y1 : 0.0);
  const double dmin = std::sqrt(nx * nx + ny * ny);
  if (dmin > rg + 1e-6) return;  // touches no segment of length <= rg
  const double fx = std::max(-x0, x1);
  const double fy = std::max(-y0, y1);
  const double dmax = std::sqrt(fx * fx + fy * fy);

  // p is outside the closed square (kGridLineMargin), so the span is shorter than a half turn and
  // the corners can be unwrapped around the direction of the square's centre.
  const double ref = pseudoAngle(x0 + 0.5, y0 + 0.5);
  const double xs[2] = {x0, x1};
  const double ys[2] = {y0, y1};
  double lo = kInf;
  double hi = -kInf;
  for (double cx : xs)
    for (double cy : ys) {
      double a = pseudoAngle(cx, cy);
      if (a - ref > 2.0) a -= 4.0;
      if (ref - a > 2.0) a += 4.0;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }

  const int touch_lo = static_cast<int>(std::floor((lo - kEps) * inv_bin_width));
  const int touch_hi = static_cast<int>(std::floor((hi + kEps) * inv_bin_width));
  for (int b = touch_lo; b <= touch_hi; ++b) {
    double& v = buf.clear_dist[static_cast<std::size_t>(wrapBin(b, bins))];
    v = std::min(v, dmin);
  }
  const int shade_lo = static_cast<int>(std::ceil((lo + kEps) * inv_bin_width));
  const int shade_hi = static_cast<int>(std::floor((hi - kEps) * inv_bin_width)) - 1;
  for (int b = shade_lo; b <= shade_hi; ++b) {
    double& v = buf.shadow_dist[static_cast<std::size_t>(wrapBin(b, bins))];
    v = std::min(v, dmax);
  }
}

}  // namespace

namespace {

// Midpoints of the faces turned toward the sensor, moved inside the cell by kFaceInset so that the
// blocker itself is the segment's end cell (excluded from the test). A sight line then reaches the
// face without touching the neighbouring squares down to grazing angles of atan(2 * kFaceInset).
// `shadowed(m)` may report a midpoint m whose segment provably crosses another blocker; such a face
// is not traced.
template <class Shadowed>
bool anyFaceVisible(BlockingView truth_blocking, Vec2 pg, Cell b, Shadowed&& shadowed) {
  constexpr double kFaceInset = 1e-3;
  const double cx = b.x + 0.5, cy = b.y + 0.5;
  auto visible = [&](Vec2 m) { return !shadowed(m) && segmentClear(truth_blocking, pg, m); };
  if (pg.x < b.x && visible({b.x + kFaceInset, cy})) return true;
  if (pg.x > b.x + 1 && visible({b.x + 1 - kFaceInset, cy})) return true;
  if (pg.y < b.y && visible({cx, b.y + kFaceInset})) return true;
  if (pg.y > b.y + 1 && visible({cx, b.y + 1 - kFaceInset})) return true;
  return false;
}

// Without angular tables every face is traced.
constexpr auto kNoShadowTable = [](Vec2) { return false; };

}  // namespace

bool blockerSurfaceVisible(BlockingView truth_blocking, Vec2 pg, Cell b) {
  return anyFaceVisible(truth_blocking, pg, b, kNoShadowTable);
}

Grid<std::uint8_t> blockingMask(const TruthMap& truth) {
  Grid<std::uint8_t> mask(truth.cells.width(), truth.cells.height(), 0);
  for (int i = 0; i < mask.size(); ++i) mask[i] = blocksSight(truth.cells[i]) ? 1 : 0;
  return mask;
}

int senseReference(const TruthMap& truth, BlockingView truth_blocking, Vec2 position,
                   double range, BeliefMap& belief) {
  assert(range > 0.0);
  const GridGeometry& g = truth.geometry;
  assert(belief.geometry() == g && truth_blocking.width() == g.width &&
         truth_blocking.height() == g.height);
  const Vec2 pg = g.toGridUnits(position);
  const Window win = windowAround(pg, range / g.resolution, g.width, g.height);
  int changed = 0;
  for (int y = win.y0; y <= win.y1; ++y)
    for (int x = win.x0; x <= win.x1; ++x) {
      const Vec2 c = g.cellCentre(Cell{x, y});
      if (!inSensorRange(c, position, range)) continue;
      const bool seen = segmentClear(truth_blocking, g, position, c) ||
                        (truth_blocking.at(x, y) && blockerSurfaceVisible(truth_blocking, pg, {x, y}));
      if (seen) changed += observeSeen(truth, y * g.width + x, belief);
    }
  return changed;
}

int sense(const TruthMap& truth, BlockingView truth_blocking, Vec2 position, double range,
          BeliefMap& belief, SensorScratch& scratch) {
  assert(range > 0.0);
  const GridGeometry& g = truth.geometry;
  assert(belief.geometry() == g && truth_blocking.width() == g.width &&
         truth_blocking.height() == g.height);
  const Vec2 pg = g.toGridUnits(position);
  const Cell own{static_cast<int>(std::floor(pg.x)), static_cast<int>(std::floor(pg.y))};
  if (!g.contains(own)) return 0;  // segmentClear sees nothing from outside the map
  SensorScratchAccess::Buffers& buf = SensorScratchAccess::of(scratch);
  const double rg = range / g.resolution;
  const Window win = windowAround(pg, rg, g.width, g.height);
  const int w = g.width;

  buf.targets.clear();
  for (int y = win.y0; y <= win.y1; ++y)
    for (int x = win.x0; x <= win.x1; ++x) {
      const int i = y * w + x;
      if (belief.isKnown(i)) continue;
      if (inSensorRange(g.cellCentre(Cell{x, y}), position, range)) buf.targets.push_back(i);
    }
  if (buf.targets.empty()) return 0;

  int changed = 0;
  // Blockers hidden at their centre may still show a face: tested after the main pass.
  buf.hidden_blockers.clear();
  auto hidden = [&](int i) {
    if (truth_blocking[i]) buf.hidden_blockers.push_back(i);
  };
  auto trace = [&](int i) {
    ++scratch.rays_traced;
    if (segmentClear(truth_blocking, g, position, g.cellCentre(i))) {
      changed += observeSeen(truth, i, belief);
    } else {
      hidden(i);
    }
  };
  // `shadowed` decides face midpoints from the angular tables when they exist (the last call).
  auto faces = [&](auto&& shadowed) {
    for (int i : buf.hidden_blockers)
      if (anyFaceVisible(truth_blocking, pg, g.cellOf(i), shadowed)) changed += observeSeen(truth, i, belief);
  };
  auto traceAll = [&] {
    for (int i : buf.targets) trace(i);
    faces(kNoShadowTable);
    return changed;
  };

  const double fx = pg.x - own.x;
  const double fy = pg.y - own.y;
  if (fx < kGridLineMargin || fx > 1.0 - kGridLineMargin || fy < kGridLineMargin ||
      fy > 1.0 - kGridLineMargin)
    return traceAll();

  // The blockers the angular tables would stamp: every one in the window but p's own cell.
  buf.blockers.clear();
  for (int y = win.y0; y <= win.y1; ++y) {
    const std::uint8_t* row = truth_blocking.data() + static_cast<std::ptrdiff_t>(y) * w;
    for (int x = win.x0; x <= win.x1; ++x)
      if (row[x] && !(x == own.x && y == own.y)) buf.blockers.push_back(y * w + x);
  }
  // Few targets (late in a run, most of the disk is known) are cheaper to trace one by one than
  // stamping every blocker of the window; both decide exactly as the reference does.
  if (static_cast<double>(buf.targets.size()) * (rg + kTraceOverheadCells) <
      kStampCostInTraceCells * static_cast<double>(buf.blockers.size())) {
    ++scratch.traced_calls;
    return traceAll();
  }
  ++scratch.table_calls;

  const int bins = static_cast<int>(std::clamp(std::ceil(kBinsPerRangeCell * rg), double(kMinBins), double(kMaxBins)));
  // The margins kEps dwarf the rounding of a product by the inverse instead of a division.
  const double inv_bin_width = bins / 4.0;
  buf.clear_dist.assign(static_cast<std::size_t>(bins), kInf);
  buf.shadow_dist.assign(static_cast<std::size_t>(bins), kInf);
  for (const int i : buf.blockers) stampBlocker(i % w, i / w, pg, rg, inv_bin_width, bins, buf);

  for (int i : buf.targets) {
    const Cell c = g.cellOf(i);
    if (c == own) {
      trace(i);
      continue;
    }
    const double dx = c.x + 0.5 - pg.x;
    const double dy = c.y + 0.5 - pg.y;
    const double d = std::sqrt(dx * dx + dy * dy);
    const int b = std::min(bins - 1, static_cast<int>(pseudoAngle(dx, dy) * inv_bin_width));
    if (d < buf.clear_dist[static_cast<std::size_t>(b)] + (0.5 - kEps)) {
      ++scratch.cells_decided;
      changed += observeSeen(truth, i, belief);
    } else if (d > buf.shadow_dist[static_cast<std::size_t>(b)] - (0.5 - kEps)) {
      ++scratch.cells_decided;
      hidden(i);
    } else {
      trace(i);
    }
  }
  // A face midpoint m lies inside its own blocker b, so a bin's shadow distance can only come from b
  // when it exceeds |m - p|; beyond the shadow distance (the farthest corner of a square S whose
  // span strictly contains the bin) the ray has crossed S's interior, S != b: the face is hidden.
  faces([&](Vec2 m) {
    const double dx = m.x - pg.x;
    const double dy = m.y - pg.y;
    const int b = std::min(bins - 1, static_cast<int>(pseudoAngle(dx, dy) * inv_bin_width));
    return std::sqrt(dx * dx + dy * dy) > buf.shadow_dist[static_cast<std::size_t>(b)] + kEps;
  });
  return changed;
}

}  // namespace dc
