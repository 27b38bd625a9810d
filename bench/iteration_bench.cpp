// Macro benchmarks: one whole Simulation::step() (fields, decisions, motion, sensing, metrics).
// Maps are generated in code (the office is the bundled data/maps/office.txt):
//   Room64     empty 64 x 64 room, exploring from the start (re-created when the run ends)
//   Office     bundled 200 x 100 office, exploring from the start (re-created when the run ends)
//   Maze1024   1024 x 1024 maze (14-cell corridors), fully explored, robots covering
//   Blocks2048 2048 x 2048 random blocks (~15 % blocked), fully explored, robots covering
// Argument: robot count (1, 4, 16, 64). BM_PlainBfs* is one 4-neighbour BFS over the free cells
// of the same big map, the yardstick of the "within 4x of a BFS" target.
// All DisCoverage, r = 2 m, v = 0.1 m/iteration, 0.1 m cells, seeded starts.

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "discoverage/io/map_loader.hpp"
#include "discoverage/sim/simulation.hpp"

namespace {

dc::TruthMap emptyRoom(int w, int h) {
  dc::TruthMap t{dc::GridGeometry{w, h, 0.1, {0.0, 0.0}},
                 dc::Grid<dc::Truth>(w, h, dc::Truth::Free)};
  for (int x = 0; x < w; ++x) t.cells.at(x, 0) = t.cells.at(x, h - 1) = dc::Truth::Obstacle;
  for (int y = 0; y < h; ++y) t.cells.at(0, y) = t.cells.at(w - 1, y) = dc::Truth::Obstacle;
  return t;
}

// Perfect maze on a grid of `pitch`-cell rooms with 2-cell walls (iterative backtracker).
dc::TruthMap maze(int size, int pitch, std::uint64_t seed) {
  dc::TruthMap t{dc::GridGeometry{size, size, 0.1, {0.0, 0.0}},
                 dc::Grid<dc::Truth>(size, size, dc::Truth::Obstacle)};
  const int n = size / pitch;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(n * n), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  std::mt19937_64 rng(seed);
  auto carve = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) t.cells.at(x, y) = dc::Truth::Free;
  };
  carve(2, 2, pitch, pitch);
  while (!stack.empty()) {
    const int c = stack.back(), cx = c % n, cy = c / n;
    int options[4], count = 0;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + dx[k], ny = cy + dy[k];
      if (nx >= 0 && ny >= 0 && nx < n && ny < n && !seen[static_cast<std::size_t>(ny * n + nx)])
        options[count++] = k;
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng() % static_cast<std::uint64_t>(count)];
    const int nx = cx + dx[k], ny = cy + dy[k];
    seen[static_cast<std::size_t>(ny * n + nx)] = 1;
    stack.push_back(ny * n + nx);
    carve(nx * pitch + 2, ny * pitch + 2, nx * pitch + pitch, ny * pitch + pitch);
    // Open the wall between the two rooms.
    const int lx = std::min(cx, nx) * pitch + 2, ly = std::min(cy, ny) * pitch + 2;
    if (dx[k] != 0)
      carve(lx, ly, lx + 2 * pitch - 2, ly + pitch - 2);
    else
      carve(lx, ly, lx + pitch - 2, ly + 2 * pitch - 2);
  }
  return t;
}

// Random axis-aligned blocks of 4..40 cells until about `fraction` of the map is blocked.
dc::TruthMap randomBlocks(int size, double fraction, std::uint64_t seed) {
  dc::TruthMap t = emptyRoom(size, size);
  std::mt19937_64 rng(seed);
  long blocked = 0;
  const long want = static_cast<long>(fraction * size * size);
  while (blocked < want) {
    const int w = 4 + static_cast<int>(rng() % 37), h = 4 + static_cast<int>(rng() % 37);
    const int x0 = static_cast<int>(rng() % static_cast<std::uint64_t>(size - w));
    const int y0 = static_cast<int>(rng() % static_cast<std::uint64_t>(size - h));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        if (t.cells.at(x, y) == dc::Truth::Free) {
          t.cells.at(x, y) = dc::Truth::Obstacle;
          ++blocked;
        }
  }
  return t;
}

const dc::TruthMap& cachedMap(int which) {
  static const dc::TruthMap room = emptyRoom(64, 64);
  static const dc::TruthMap office = dc::io::loadMap(DISCOVERAGE_BENCH_DATA_DIR "/maps/office.txt");
  static const dc::TruthMap big_maze = maze(1024, 16, 11);
  static const dc::TruthMap blocks = randomBlocks(2048, 0.15, 12);
  switch (which) {
    case 0:
      return room;
    case 1:
      return office;
    case 2:
      return big_maze;
    default:
      return blocks;
  }
}

std::unique_ptr<dc::Simulation> makeSim(const dc::TruthMap& truth, int robots, bool explored) {
  dc::SimConfig c;
  c.sensor_range = 2.0;
  c.speed = 0.1;
  c.max_iterations = 1 << 30;
  c.stall_iterations = 1 << 30;
  if (explored) c.coverage_iterations = 1 << 30;
  std::mt19937_64 rng(static_cast<std::uint64_t>(robots) * 7919u);
  std::vector<dc::Vec2> starts = dc::randomStarts(truth, robots, 0.0, rng);
  auto sim = std::make_unique<dc::Simulation>(truth, c, std::move(starts),
                                              dc::makeStrategy("discoverage", {}).value());
  if (explored) sim->revealAll();
  return sim;
}

void iteration(benchmark::State& state, int which, bool explored) {
  const dc::TruthMap& truth = cachedMap(which);
  const int robots = static_cast<int>(state.range(0));
  auto sim = makeSim(truth, robots, explored);
  if (explored)
    for (int k = 0; k < 3; ++k) sim->step();  // buffers grown, robots settled into coverage
  for (auto _ : state) {
    if (!sim->step()) {
      state.PauseTiming();
      sim = makeSim(truth, robots, explored);
      state.ResumeTiming();
    }
  }
  state.counters["cells"] = truth.cells.size();
  state.counters["known_free"] = sim->belief().knownFreeCount();
}

void BM_IterationRoom64(benchmark::State& s) {
  iteration(s, 0, false);
}
void BM_IterationOffice(benchmark::State& s) {
  iteration(s, 1, false);
}
void BM_IterationMaze1024Explored(benchmark::State& s) {
  iteration(s, 2, true);
}
void BM_IterationBlocks2048Explored(benchmark::State& s) {
  iteration(s, 3, true);
}

void plainBfs(benchmark::State& state, int which) {
  const dc::TruthMap& truth = cachedMap(which);
  const int w = truth.geometry.width, n = truth.cells.size();
  std::vector<int> dist(static_cast<std::size_t>(n)), queue(static_cast<std::size_t>(n));
  int start = 0;
  while (truth.cells[start] != dc::Truth::Free) ++start;
  for (auto _ : state) {
    std::fill(dist.begin(), dist.end(), -1);
    int head = 0, tail = 0;
    queue[static_cast<std::size_t>(tail++)] = start;
    dist[static_cast<std::size_t>(start)] = 0;
    while (head < tail) {
      const int c = queue[static_cast<std::size_t>(head++)];
      for (const int nb : {c + 1, c - 1, c + w, c - w}) {
        if (nb < 0 || nb >= n || truth.cells[nb] != dc::Truth::Free ||
            dist[static_cast<std::size_t>(nb)] >= 0)
          continue;
        dist[static_cast<std::size_t>(nb)] = dist[static_cast<std::size_t>(c)] + 1;
        queue[static_cast<std::size_t>(tail++)] = nb;
      }
    }
    benchmark::DoNotOptimize(tail);
  }
}
void BM_PlainBfsMaze1024(benchmark::State& s) {
  plainBfs(s, 2);
}
void BM_PlainBfsBlocks2048(benchmark::State& s) {
  plainBfs(s, 3);
}

}  // namespace

BENCHMARK(BM_IterationRoom64)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IterationOffice)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IterationMaze1024Explored)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK(BM_IterationBlocks2048Explored)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK(BM_PlainBfsMaze1024)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_PlainBfsBlocks2048)->Unit(benchmark::kMillisecond)->Iterations(10);
