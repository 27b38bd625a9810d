// Geodesic field, partition and direction field against a plain 4-neighbour BFS over the same
// free cells (the yardstick: the goal is Dijkstra + direction field within 3x of it).
// BM_GoalRatio runs both BFS variants and Dijkstra + direction field on the same map in one run.
// BM_DijkstraKernel compares the AVX-512, AVX2 and portable Octile search kernels, and
// BM_GoalRatioKernel runs BM_GoalRatio with the AVX2 and portable ones.
// Maps: 0 = empty room, 1 = maze (3-cell corridors), 2 = random blocks (~20 % blocked).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <cstdint>
#include <random>
#include <vector>

#include "discoverage/core/direction_field.hpp"
#include "discoverage/core/geodesic.hpp"

namespace {

using dc::Grid;

Grid<std::uint8_t> makeTraversable(int n, int kind) {
  Grid<std::uint8_t> t(n, n, 1);
  std::mt19937 rng(1234u + static_cast<unsigned>(n) * 3u + static_cast<unsigned>(kind));
  if (kind == 1) {
    // Coarse cells of 4: 3 free + 1 wall, passages carved by a seeded depth-first search.
    t.fill(0);
    const int m = n / 4;
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(m) * m, 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    auto carve = [&](int cx, int cy, int w, int h) {
      for (int y = cy; y < cy + h && y < n; ++y)
        for (int x = cx; x < cx + w && x < n; ++x) t.at(x, y) = 1;
    };
    carve(0, 0, 3, 3);
    while (!stack.empty()) {
      const int c = stack.back();
      const int x = c % m, y = c / m;
      int opts[4], k = 0;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        const int nx = x + dx[d], ny = y + dy[d];
        if (nx >= 0 && ny >= 0 && nx < m && ny < m && !seen[ny * m + nx]) opts[k++] = d;
      }
      if (k == 0) {
        stack.pop_back();
        continue;
      }
      const int d = opts[std::uniform_int_distribution<int>(0, k - 1)(rng)];
      const int nx = x + dx[d], ny = y + dy[d];
      seen[ny * m + nx] = 1;
      carve(4 * nx, 4 * ny, 3, 3);
      carve(4 * std::min(x, nx), 4 * std::min(y, ny), dx[d] ? 7 : 3, dy[d] ? 7 : 3);
      stack.push_back(ny * m + nx);
    }
  } else if (kind == 2) {
    std::uniform_int_distribution<int> pos(0, n - 1), size(2, std::max(3, n / 32));
    long blocked = 0;
    while (blocked < static_cast<long>(n) * n / 5) {
      const int x0 = pos(rng), y0 = pos(rng), w = size(rng), h = size(rng);
      for (int y = y0; y < std::min(n, y0 + h); ++y)
        for (int x = x0; x < std::min(n, x0 + w); ++x)
          if (t.at(x, y)) {
            t.at(x, y) = 0;
            ++blocked;
          }
    }
  }
  return t;
}

struct Scene {
  Grid<std::uint8_t> trav;
  Grid<std::uint8_t> blocking;
  dc::GridGeometry geo;
  std::vector<dc::Vec2> sources;
};

Scene makeScene(int n, int kind, int source_count) {
  Scene s;
  s.trav = makeTraversable(n, kind);
  s.blocking = Grid<std::uint8_t>(n, n, 0);
  for (int i = 0; i < s.trav.size(); ++i) s.blocking[i] = s.trav[i] ? 0 : 1;
  s.geo = dc::GridGeometry{n, n, 0.1, {0.0, 0.0}};
  std::mt19937 rng(99u + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> u(0.0, n * 0.1);
  while (static_cast<int>(s.sources.size()) < source_count) {
    const dc::Vec2 p{u(rng), u(rng)};
    if (s.trav.at(s.geo.cellAt(p))) s.sources.push_back(p);
  }
  return s;
}

void setCounters(benchmark::State& state, const Scene& s) {
  int free_cells = 0;
  for (auto c : s.trav) free_cells += c != 0;
  state.counters["free_cells"] = free_cells;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * free_cells);
}

// Plain BFS: 4-neighbour FIFO flood from the first source over the same free cells.
void plainBfs(const Scene& s, Grid<std::int32_t>& dist, std::vector<int>& queue) {
  const int w = s.geo.width, h = s.geo.height;
  dist.reset(w, h, -1);
  std::size_t head = 0, tail = 0;
  const int start = s.geo.index(s.geo.cellAt(s.sources[0]));
  dist[start] = 0;
  queue[tail++] = start;
  const std::uint8_t* t = s.trav.data();
  std::int32_t* d = dist.data();
  while (head < tail) {
    const int u = queue[head++];
    const int x = u % w, y = u / w;
    const std::int32_t nd = d[u] + 1;
    auto visit = [&](int v) {
      if (t[v] && d[v] < 0) {
        d[v] = nd;
        queue[tail++] = v;
      }
    };
    if (x > 0) visit(u - 1);
    if (x + 1 < w) visit(u + 1);
    if (y > 0) visit(u - w);
    if (y + 1 < h) visit(u + w);
  }
  benchmark::DoNotOptimize(dist.data());
}

// The same flood written for speed: a padded distance grid (border and blocked cells -2, built
// from the mask in every call) so the loop needs no coordinates, divisions or bounds checks.
void paddedBfs(const Scene& s, std::vector<std::int32_t>& dist, std::vector<int>& queue) {
  const int w = s.geo.width, h = s.geo.height, W = w + 2;
  dist.assign(static_cast<std::size_t>(W) * (h + 2), -2);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* t = s.trav.data() + static_cast<std::ptrdiff_t>(y) * w;
    std::int32_t* row = dist.data() + static_cast<std::ptrdiff_t>(y + 1) * W + 1;
    for (int x = 0; x < w; ++x) row[x] = t[x] ? -1 : -2;
  }
  const dc::Cell c = s.geo.cellAt(s.sources[0]);
  std::int32_t* d = dist.data();
  std::size_t head = 0, tail = 0;
  const int start = (c.y + 1) * W + c.x + 1;
  d[start] = 0;
  queue[tail++] = start;
  while (head < tail) {
    const int u = queue[head++];
    const std::int32_t nd = d[u] + 1;
    for (int v : {u + 1, u - 1, u + W, u - W})
      if (d[v] == -1) {
        d[v] = nd;
        queue[tail++] = v;
      }
  }
  benchmark::DoNotOptimize(dist.data());
}

void BM_Bfs(benchmark::State& state) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  Grid<std::int32_t> dist;
  std::vector<int> queue(static_cast<std::size_t>(s.geo.width) * s.geo.height);
  for (auto _ : state) plainBfs(s, dist, queue);
  setCounters(state, s);
}

// The scene of the first three arguments (n, map, sources), its field computed once to grow the
// buffers and then once per iteration.
void timeGeodesicField(benchmark::State& state, dc::DistanceMode mode,
                       dc::GeodesicScratch& scratch) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                            static_cast<int>(state.range(2)));
  dc::GeodesicField field;
  dc::computeGeodesicField(s.trav, s.geo, s.sources, mode, field, scratch);
  for (auto _ : state) {
    dc::computeGeodesicField(s.trav, s.geo, s.sources, mode, field, scratch);
    benchmark::DoNotOptimize(field.distance.data());
  }
  setCounters(state, s);
}

void BM_Dijkstra(benchmark::State& state) {
  dc::GeodesicScratch scratch;
  timeGeodesicField(state, state.range(3) ? dc::DistanceMode::AnyAngle : dc::DistanceMode::Octile,
                    scratch);
}

// A kernel argument: 0 = AVX-512, 1 = AVX2, 2 = portable. A vector kernel the CPU lacks runs as
// portable.
dc::SearchKernel kernelArgument(std::int64_t argument) {
  const dc::SearchKernel kernels[] = {dc::SearchKernel::Avx512, dc::SearchKernel::Avx2,
                                      dc::SearchKernel::Portable};
  return kernels[argument];
}

// The counter `ran`: which kernel a request of `kernel` ran as (0, 1, 2 as the argument).
void countKernelRan(benchmark::State& state, dc::SearchKernel kernel) {
  const dc::SearchKernel ran = dc::resolveSearchKernel(kernel);
  state.counters["ran"] = ran == dc::SearchKernel::Avx512 ? 0
                          : ran == dc::SearchKernel::Avx2 ? 1
                                                          : 2;
}

// The Octile search with a chosen kernel (the fourth argument).
void BM_DijkstraKernel(benchmark::State& state) {
  dc::GeodesicScratch scratch;
  scratch.kernel = kernelArgument(state.range(3));
  timeGeodesicField(state, dc::DistanceMode::Octile, scratch);
  countKernelRan(state, scratch.kernel);
}

// Partition = the owner grid of the multi-source field, plus counting each source's cells.
void BM_Partition(benchmark::State& state) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                            static_cast<int>(state.range(2)));
  dc::GeodesicField field;
  dc::GeodesicScratch scratch;
  std::vector<int> cells_per_source(s.sources.size());
  dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, scratch);
  for (auto _ : state) {
    dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, scratch);
    std::fill(cells_per_source.begin(), cells_per_source.end(), 0);
    for (int v : field.order) ++cells_per_source[static_cast<std::size_t>(field.owner[v])];
    benchmark::DoNotOptimize(cells_per_source.data());
  }
  setCounters(state, s);
}

void BM_DirectionField(benchmark::State& state) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                            static_cast<int>(state.range(2)));
  dc::GeodesicField field;
  dc::GeodesicScratch gs;
  dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, gs);
  dc::DirectionField dir;
  dc::DirectionScratch ds;
  dc::computeDirectionField(s.blocking, s.geo, s.sources, field, dir, ds);  // grow the buffers
  for (auto _ : state) {
    dc::computeDirectionField(s.blocking, s.geo, s.sources, field, dir, ds);
    benchmark::DoNotOptimize(dir.first_corner.data());
  }
  setCounters(state, s);
}

// One cell's first corner by its parent chain (firstCornerOf), what a coordinated robot needs for
// its assigned target instead of a direction field: 16 reached cells spread over the settle order,
// the last one the farthest; items are those calls. Compare with BM_DirectionField/.../sources:1.
void BM_FirstCornerOf(benchmark::State& state) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  dc::GeodesicField field;
  dc::GeodesicScratch gs;
  dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, gs);
  std::vector<int> cells;
  const std::size_t reached = field.order.size();
  for (std::size_t k = 1; k <= 16; ++k) cells.push_back(field.order[k * (reached - 1) / 16]);
  for (auto _ : state)
    for (int q : cells) benchmark::DoNotOptimize(dc::firstCornerOf(s.blocking, s.geo, s.sources[0], field, q));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 16);
  state.counters["cells"] = static_cast<double>(s.geo.cellCount());
}

// The goal metric: Octile Dijkstra + direction field, to compare with BM_Bfs.
void BM_DijkstraPlusDirection(benchmark::State& state) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                            static_cast<int>(state.range(2)));
  dc::GeodesicField field;
  dc::GeodesicScratch gs;
  dc::DirectionField dir;
  dc::DirectionScratch ds;
  dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, gs);
  dc::computeDirectionField(s.blocking, s.geo, s.sources, field, dir, ds);  // grow the buffers
  for (auto _ : state) {
    dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, gs);
    dc::computeDirectionField(s.blocking, s.geo, s.sources, field, dir, ds);
    benchmark::DoNotOptimize(dir.first_corner.data());
  }
  setCounters(state, s);
}

// The goal in one benchmark: per iteration, the plain BFS, the padded BFS and Octile
// Dijkstra + direction field on the same map, each timed in process CPU time (robust on a shared
// machine). Counters: milliseconds of each and the ratios of Dijkstra + direction to each BFS.
void timeGoalRatio(benchmark::State& state, dc::SearchKernel kernel) {
  const Scene s = makeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                            static_cast<int>(state.range(2)));
  Grid<std::int32_t> bfs_dist;
  std::vector<std::int32_t> padded_dist;
  std::vector<int> queue(static_cast<std::size_t>(s.geo.width + 2) * (s.geo.height + 2));
  dc::GeodesicField field;
  dc::GeodesicScratch gs;
  gs.kernel = kernel;
  dc::DirectionField dir;
  dc::DirectionScratch ds;
  auto dijkstraPlusDirection = [&] {
    dc::computeGeodesicField(s.trav, s.geo, s.sources, dc::DistanceMode::Octile, field, gs);
    dc::computeDirectionField(s.blocking, s.geo, s.sources, field, dir, ds);
    benchmark::DoNotOptimize(dir.first_corner.data());
  };
  plainBfs(s, bfs_dist, queue);  // grow every buffer
  paddedBfs(s, padded_dist, queue);
  dijkstraPlusDirection();
  double t_bfs = 0.0, t_padded = 0.0, t_dpd = 0.0;
  auto cpu = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  for (auto _ : state) {
    const double t0 = cpu();
    plainBfs(s, bfs_dist, queue);
    const double t1 = cpu();
    paddedBfs(s, padded_dist, queue);
    const double t2 = cpu();
    dijkstraPlusDirection();
    const double t3 = cpu();
    t_bfs += t1 - t0;
    t_padded += t2 - t1;
    t_dpd += t3 - t2;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["bfs_ms"] = 1e3 * t_bfs / it;
  state.counters["bfs_padded_ms"] = 1e3 * t_padded / it;
  state.counters["dij_dir_ms"] = 1e3 * t_dpd / it;
  state.counters["ratio_bfs"] = t_bfs > 0.0 ? t_dpd / t_bfs : 0.0;
  state.counters["ratio_padded"] = t_padded > 0.0 ? t_dpd / t_padded : 0.0;
}

void BM_GoalRatio(benchmark::State& state) {
  timeGoalRatio(state, dc::SearchKernel::Fastest);
}

// The goal with a chosen search kernel (the fourth argument as in BM_DijkstraKernel), for CPUs
// without AVX-512; the counter `ran` says which kernel ran.
void BM_GoalRatioKernel(benchmark::State& state) {
  const dc::SearchKernel kernel = kernelArgument(state.range(3));
  timeGoalRatio(state, kernel);
  countKernelRan(state, kernel);
}

void sizesAndMaps(benchmark::internal::Benchmark* b, bool with_sources) {
  for (int n : {64, 256, 1024, 2048})
    for (int kind : {0, 1, 2}) {
      if (!with_sources) {
        b->Args({n, kind});
        continue;
      }
      for (int sources : {1, 16}) b->Args({n, kind, sources});
    }
  b->ArgNames(with_sources ? std::vector<std::string>{"n", "map", "sources"}
                           : std::vector<std::string>{"n", "map"});
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Bfs)->Apply([](auto* b) { sizesAndMaps(b, false); });
BENCHMARK(BM_Dijkstra)->Apply([](auto* b) {
  for (int n : {64, 256, 1024, 2048})
    for (int kind : {0, 1, 2})
      for (int sources : {1, 16}) b->Args({n, kind, sources, 0});
  // AnyAngle is O(cells * line-of-sight length): small maps only.
  for (int n : {64, 256})
    for (int kind : {0, 1, 2}) b->Args({n, kind, 1, 1});
  b->ArgNames({"n", "map", "sources", "anyangle"});
  b->Unit(benchmark::kMillisecond);
});
BENCHMARK(BM_DijkstraKernel)->Apply([](auto* b) {
  for (int n : {256, 1024, 2048})
    for (int kind : {0, 1, 2})
      for (int sources : {1, 16})
        for (int kernel : {0, 1, 2}) b->Args({n, kind, sources, kernel});
  b->ArgNames({"n", "map", "sources", "kernel"});
  b->Unit(benchmark::kMillisecond);
});
BENCHMARK(BM_Partition)->Apply([](auto* b) {
  for (int n : {64, 256, 1024, 2048})
    for (int kind : {0, 1, 2}) b->Args({n, kind, 16});
  b->ArgNames({"n", "map", "sources"});
  b->Unit(benchmark::kMillisecond);
});
BENCHMARK(BM_DirectionField)->Apply([](auto* b) { sizesAndMaps(b, true); });
BENCHMARK(BM_DijkstraPlusDirection)->Apply([](auto* b) { sizesAndMaps(b, true); });
BENCHMARK(BM_FirstCornerOf)->Apply([](auto* b) {
  for (int n : {64, 256, 1024, 2048})
    for (int kind : {0, 1, 2}) b->Args({n, kind});
  b->ArgNames({"n", "map"});
  b->Unit(benchmark::kMicrosecond);
});
BENCHMARK(BM_GoalRatio)->Apply([](auto* b) { sizesAndMaps(b, true); });
BENCHMARK(BM_GoalRatioKernel)->Apply([](auto* b) {
  for (int kind : {0, 1, 2})
    for (int sources : {1, 16})
      for (int kernel : {1, 2}) b->Args({1024, kind, sources, kernel});
  b->ArgNames({"n", "map", "sources", "kernel"});
  b->Unit(benchmark::kMillisecond);
});

}  // namespace
