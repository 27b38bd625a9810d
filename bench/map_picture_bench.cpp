// The map picture of a large map drawn again after a small change, as the studio and
// `run --animate` do for every frame:
//   MapPicture/full   : renderMapRaster(scene, style), every cell drawn with Cairo.
//   MapPicture/cached : renderMapRaster(scene, style, cache), only the cells whose colour changed.
// 1000 x 1700 cells at 1 px (the studio's view of such a map), half of it explored with scattered
// obstacles (short runs of equal colour, as on real maps), a 40 x 40-cell block changing before
// each picture (about one step of a sensing robot), one robot drawn.

#include <benchmark/benchmark.h>

#include <vector>

#include "discoverage/core/belief_map.hpp"
#include "discoverage/render/map_picture.hpp"

namespace dc {
namespace {

constexpr int kWidth = 1000, kHeight = 1700, kBlock = 40;

struct Bench {
  BeliefMap belief{GridGeometry{kWidth, kHeight, 0.05, {0.0, 0.0}}};
  std::vector<RobotState> robot{RobotState{{1.0, 1.0}, 0.0, 0.0, RobotMode::Explore}};
  render::MapStyle style{1, 24, 1600};
  int next = 0;

  Bench() {
    for (int y = 0; y < kHeight / 2; ++y)
      for (int x = 0; x < kWidth; ++x)
        belief.observe(belief.knowledge().index(x, y), (x * 7 + y * 13) % 11 == 0 ? Knowledge::Obstacle : Knowledge::Free);
  }

  render::MapScene scene() const {
    render::MapScene s;
    s.belief = &belief;
    s.trajectory = robot;
    s.robot_count = 1;
    s.sensor_range = 2.0;
    return s;
  }
  // Observes the next block of cells (row by row across the map, then again from the start).
  void change() {
    const int per_row = kWidth / kBlock;
    const int bx = (next % per_row) * kBlock, by = (next / per_row) % (kHeight / kBlock) * kBlock;
    ++next;
    for (int y = by; y < by + kBlock; ++y)
      for (int x = bx; x < bx + kBlock; ++x)
        belief.observe(belief.knowledge().index(x, y), (x + y) % 17 == 0 ? Knowledge::Obstacle : Knowledge::Free);
  }
};

void BM_MapPictureFull(benchmark::State& state) {
  Bench b;
  for (auto _ : state) {
    b.change();
    benchmark::DoNotOptimize(render::renderMapRaster(b.scene(), b.style));
  }
}
BENCHMARK(BM_MapPictureFull)->Name("MapPicture/full")->Unit(benchmark::kMillisecond);

void BM_MapPictureCached(benchmark::State& state) {
  Bench b;
  render::MapCellCache cache;
  render::renderMapRaster(b.scene(), b.style, cache);
  for (auto _ : state) {
    b.change();
    benchmark::DoNotOptimize(render::renderMapRaster(b.scene(), b.style, cache));
  }
}
BENCHMARK(BM_MapPictureCached)->Name("MapPicture/cached")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dc
