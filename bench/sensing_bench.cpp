// Sensing and frontier-update benchmarks on empty rooms, mazes and random blocks from 64x64 to
// 2048x2048 cells (0.1 m cells, sensor range 20 cells).
//   Sense/<kernel>/<map>/<size>/cold : each call senses a part of the map nobody has seen yet.
//   Sense/<kernel>/<map>/<size>/walk : a robot walks 0.7 cells per call through free space; the
//                                      belief persists (steady state of an exploration run).
//   Observe/<size>                   : BeliefMap::observe per cell (frontier + inflation update).
// Kernel "fast" is dc::sense, "reference" is dc::senseReference (one ray per cell).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/core/cell_state.hpp"
#include "discoverage/core/sensor.hpp"

namespace dc {
namespace {

constexpr double kRes = 0.1;
constexpr double kRangeCells = 20.0;
constexpr double kInflation = 0.25;

enum class MapKind { Empty, Maze, Blocks };

TruthMap makeMap(MapKind kind, int n) {
  TruthMap m{GridGeometry{n, n, kRes, {0.0, 0.0}}, Grid<Truth>(n, n, Truth::Free)};
  auto set = [&](int x, int y, Truth t) {
    if (m.cells.contains(x, y)) m.cells.at(x, y) = t;
  };
  std::mt19937 rng(12345u + static_cast<unsigned>(n));
  if (kind == MapKind::Maze) {
    // Perfect maze on a lattice of 6-cell pitch: 5-cell corridors, 1-cell walls.
    constexpr int kPitch = 6;
    const int cells = n / kPitch;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if (x % kPitch == 0 || y % kPitch == 0) set(x, y, Truth::Obstacle);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(cells * cells), 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      const int cx = c % cells, cy = c / cells;
      int options[4], count = 0;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        const int nx = cx + dx[d], ny = cy + dy[d];
        if (nx >= 0 && ny >= 0 && nx < cells && ny < cells && !seen[static_cast<std::size_t>(ny * cells + nx)])
          options[count++] = d;
      }
      if (count == 0) {
        stack.pop_back();
        continue;
      }
      const int d = options[std::uniform_int_distribution<int>(0, count - 1)(rng)];
      const int nx = cx + dx[d], ny = cy + dy[d];
      // Open the wall between the two lattice cells.
      const int wx = dx[d] ? (std::max(cx, nx) * kPitch) : cx * kPitch;
      const int wy = dy[d] ? (std::max(cy, ny) * kPitch) : cy * kPitch;
      for (int k = 1; k < kPitch; ++k) set(dx[d] ? wx : wx + k, dy[d] ? wy : wy + k, Truth::Free);
      seen[static_cast<std::size_t>(ny * cells + nx)] = 1;
      stack.push_back(ny * cells + nx);
    }
  } else if (kind == MapKind::Blocks) {
    std::uniform_int_distribution<int> pos(0, n - 1), size(1, 6);
    const int blocks = n * n / 60;
    for (int b = 0; b < blocks; ++b) {
      const int x0 = pos(rng), y0 = pos(rng), bw = size(rng), bh = size(rng);
      for (int y = y0; y < y0 + bh; ++y)
        for (int x = x0; x < x0 + bw; ++x) set(x, y, Truth::Obstacle);
    }
  }
  for (int k = 0; k < n; ++k) {
    set(k, 0, Truth::Obstacle);
    set(k, n - 1, Truth::Obstacle);
    set(0, k, Truth::Obstacle);
    set(n - 1, k, Truth::Obstacle);
  }
  return m;
}

struct Scenario {
  TruthMap truth;
  Grid<std::uint8_t> blocking;
  std::vector<Vec2> cold_positions;  // one per tile, tiles wider than the sensor disk
  std::vector<Vec2> walk;            // continuous robot positions, 0.7 cells apart
};

Vec2 randomFreePointIn(const TruthMap& t, int x0, int y0, int x1, int y1, std::mt19937& rng, bool& ok) {
  std::uniform_int_distribution<int> ux(x0, x1), uy(y0, y1);
  std::uniform_real_distribution<double> frac(0.05, 0.95);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int x = ux(rng), y = uy(rng);
    if (t.cells.at(x, y) != Truth::Free) continue;
    ok = true;
    return t.geometry.origin + kRes * Vec2{x + frac(rng), y + frac(rng)};
  }
  ok = false;
  return {};
}

const Scenario& scenario(MapKind kind, int n) {
  static std::map<std::pair<int, int>, std::unique_ptr<Scenario>> cache;
  auto& slot = cache[{static_cast<int>(kind), n}];
  if (slot) return *slot;
  slot = std::make_unique<Scenario>();
  Scenario& s = *slot;
  s.truth = makeMap(kind, n);
  s.blocking = blockingMask(s.truth);
  std::mt19937 rng(77u + static_cast<unsigned>(n));
  const int tile = 2 * static_cast<int>(kRangeCells) + 4;
  for (int ty = 0; ty < n; ty += tile)
    for (int tx = 0; tx < n; tx += tile) {
      const int cx = std::min(n - 1, tx + tile / 2), cy = std::min(n - 1, ty + tile / 2);
      bool ok = false;
      const Vec2 p = randomFreePointIn(s.truth, std::max(0, cx - 3), std::max(0, cy - 3), std::min(n - 1, cx + 3),
                                       std::min(n - 1, cy + 3), rng, ok);
      if (ok) s.cold_positions.push_back(p);
    }
  // Random walk with momentum through free cells.
  bool ok = false;
  Vec2 p = randomFreePointIn(s.truth, 1, 1, n - 2, n - 2, rng, ok);
  std::uniform_real_distribution<double> turn(-0.6, 0.6);
  double heading = 0.3;
  for (int k = 0; k < 20000; ++k) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Vec2 q = p + (0.7 * kRes) * unitVector(heading);
      const Cell c = s.truth.geometry.cellAt(q);
      if (s.truth.geometry.contains(c) && s.truth.cells.at(c) == Truth::Free) {
        p = q;
        break;
      }
      heading += 1.0 + turn(rng);
    }
    heading += turn(rng) * 0.3;
    s.walk.push_back(p);
  }
  return s;
}

template <bool kFast>
int runSense(const Scenario& s, Vec2 p, BeliefMap& belief, SensorScratch& scratch) {
  if constexpr (kFast) return sense(s.truth, s.blocking, p, kRangeCells * kRes, belief, scratch);
  return senseReference(s.truth, s.blocking, p, kRangeCells * kRes, belief);
}

template <bool kFast>
void BM_SenseCold(benchmark::State& state) {
  const Scenario& s = scenario(static_cast<MapKind>(state.range(0)), static_cast<int>(state.range(1)));
  BeliefMap belief(s.truth.geometry, kInflation);
  SensorScratch scratch;
  std::size_t next = 0;
  std::int64_t changed = 0;
  for (auto _ : state) {
    if (next == s.cold_positions.size()) {
      state.PauseTiming();
      belief = BeliefMap(s.truth.geometry, kInflation);
      next = 0;
      state.ResumeTiming();
    }
    changed += runSense<kFast>(s, s.cold_positions[next++], belief, scratch);
  }
  state.counters["cells/call"] = benchmark::Counter(static_cast<double>(changed) / static_cast<double>(state.iterations()));
  state.counters["rays/call"] =
      benchmark::Counter(static_cast<double>(scratch.rays_traced) / static_cast<double>(state.iterations()));
}

template <bool kFast>
void BM_SenseWalk(benchmark::State& state) {
  const Scenario& s = scenario(static_cast<MapKind>(state.range(0)), static_cast<int>(state.range(1)));
  BeliefMap belief(s.truth.geometry, kInflation);
  SensorScratch scratch;
  // Warm up so the belief around the walk is in its steady state.
  for (std::size_t k = 0; k < 200; ++k) runSense<kFast>(s, s.walk[k], belief, scratch);
  scratch.rays_traced = 0;
  std::size_t next = 200;
  std::int64_t changed = 0;
  for (auto _ : state) {
    changed += runSense<kFast>(s, s.walk[next], belief, scratch);
    if (++next == s.walk.size()) next = 0;
  }
  state.counters["cells/call"] = benchmark::Counter(static_cast<double>(changed) / static_cast<double>(state.iterations()));
  state.counters["rays/call"] =
      benchmark::Counter(static_cast<double>(scratch.rays_traced) / static_cast<double>(state.iterations()));
}

void BM_Observe(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const GridGeometry geo{n, n, kRes, {0.0, 0.0}};
  std::vector<int> order(static_cast<std::size_t>(std::min(n * n, 1 << 20)));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, n * n - 1);
  for (int& i : order) i = cell(rng);
  std::bernoulli_distribution obstacle(0.2);
  std::vector<std::uint8_t> is_obstacle(order.size());
  for (auto& o : is_obstacle) o = obstacle(rng);
  BeliefMap belief(geo, kInflation);
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == order.size()) {
      state.PauseTiming();
      belief = BeliefMap(geo, kInflation);
      next = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(
        belief.observe(order[next], is_obstacle[next] ? Knowledge::Obstacle : Knowledge::Free));
    ++next;
  }
  state.SetItemsProcessed(state.iterations());
}

void mapArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"map", "size"});
  for (int kind : {0, 1, 2})
    for (int n : {64, 256, 1024, 2048}) b->Args({kind, n});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_SenseCold<true>)->Name("Sense/fast/cold")->Apply(mapArgs);
BENCHMARK(BM_SenseCold<false>)->Name("Sense/reference/cold")->Apply(mapArgs);
BENCHMARK(BM_SenseWalk<true>)->Name("Sense/fast/walk")->Apply(mapArgs);
BENCHMARK(BM_SenseWalk<false>)->Name("Sense/reference/walk")->Apply(mapArgs);
BENCHMARK(BM_Observe)->Name("Observe")->Arg(64)->Arg(256)->Arg(1024)->Arg(2048);

}  // namespace
}  // namespace dc
