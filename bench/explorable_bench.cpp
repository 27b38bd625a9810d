// The explorable cells of a run (include/discoverage/sim/explorable.hpp), computed once when a
// simulation is built: on the bundled office (200 x 100 cells at 0.1 m) and, when
// DISCOVERAGE_BENCH_MAP names a map file (ROS YAML or text), on that map, from its first cell of
// the largest free region, at robot radii 0, 0.1 and 0.3 m.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "discoverage/io/map_loader.hpp"
#include "discoverage/sim/explorable.hpp"
#include "discoverage/sim/simulation.hpp"

namespace {

void explorable(benchmark::State& state, const dc::TruthMap& truth) {
  const double radius = static_cast<double>(state.range(0)) / 100.0;
  std::mt19937_64 rng(1);
  const std::vector<dc::Vec2> starts = dc::randomStarts(truth, 1, radius, rng);
  if (starts.empty()) {
    state.SkipWithError("no start for this radius");
    return;
  }
  int cells = 0;
  for (auto _ : state) {
    const dc::Grid<std::uint8_t> e = dc::explorableCells(truth, starts, radius);
    cells = 0;
    for (const std::uint8_t v : e) cells += v;
    benchmark::DoNotOptimize(cells);
  }
  state.counters["cells"] = static_cast<double>(truth.geometry.cellCount());
  state.counters["explorable"] = cells;
}

void BM_ExplorableOffice(benchmark::State& state) {
  static const dc::TruthMap office = dc::io::loadMap(DISCOVERAGE_BENCH_DATA_DIR "/maps/office.txt");
  explorable(state, office);
}
BENCHMARK(BM_ExplorableOffice)->Arg(0)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_ExplorableMapFile(benchmark::State& state) {
  const char* path = std::getenv("DISCOVERAGE_BENCH_MAP");
  if (!path) {
    state.SkipWithError("set DISCOVERAGE_BENCH_MAP to a map file");
    return;
  }
  static const dc::TruthMap map = dc::io::loadMap(path);
  explorable(state, map);
}
BENCHMARK(BM_ExplorableMapFile)->Arg(0)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace
