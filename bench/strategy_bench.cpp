// One strategy decision (decide() only; the shared fields are computed once in the set-up) on an
// office-sized 200 x 100 map at 0.1 m with random wall blocks, partly explored: every robot has
// Mid-run belief: sensed with r = 2 m from 25 random free points and from every robot's start
// (about half the map known, hundreds of frontier cells). Compares the registered strategies.
// Arguments: strategy (0 mindist, 1 discoverage, 2 coordinated), robot count.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/registry.hpp"

namespace {

struct World {
  dc::TruthMap truth;
  dc::BeliefMap belief;
  std::vector<dc::Vec2> robots;
  std::vector<double> headings;
  dc::Grid<std::uint8_t> traversable, blocking;
  dc::GeodesicField field;
  dc::DirectionField directions;
  dc::FrontierPartition partition;

  explicit World(int robot_count) {
    const int w = 200, h = 100;
    const dc::GridGeometry geo{w, h, 0.1, {0.0, 0.0}};
    truth = dc::TruthMap{geo, dc::Grid<dc::Truth>(w, h, dc::Truth::Free)};
    std::mt19937 rng(2024u);
    std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), len(3, 30);
    for (int k = 0; k < 60; ++k) {  // wall segments, one cell thick
      const int x0 = px(rng), y0 = py(rng), l = len(rng);
      const bool horizontal = k % 2 == 0;
      for (int s = 0; s < l; ++s) {
        const int x = horizontal ? x0 + s : x0, y = horizontal ? y0 : y0 + s;
        if (x < w && y < h) truth.cells.at(x, y) = dc::Truth::Obstacle;
      }
    }
    belief = dc::BeliefMap(geo, 0.0);
    const dc::Grid<std::uint8_t> truth_blocking = dc::blockingMask(truth);
    dc::SensorScratch ss;
    for (int k = 0; k < 25;) {
      const dc::Cell c{px(rng), py(rng)};
      if (truth.cells.at(c) != dc::Truth::Free) continue;
      dc::sense(truth, truth_blocking, geo.cellCentre(c), 2.0, belief, ss);
      ++k;
    }
    while (static_cast<int>(robots.size()) < robot_count) {
      const dc::Cell c{px(rng), py(rng)};
      if (truth.cells.at(c) != dc::Truth::Free) continue;
      robots.push_back(geo.cellCentre(c));
      dc::sense(truth, truth_blocking, robots.back(), 2.0, belief, ss);
    }
    headings.assign(robots.size(), 0.0);
    traversable = belief.traversable();
    for (dc::Vec2 p : robots) traversable.at(geo.cellAt(p)) = 1;
    blocking.reset(w, h);
    for (int i = 0; i < blocking.size(); ++i) blocking[i] = traversable[i] ? 0 : 1;
    dc::GeodesicScratch gs;
    dc::DirectionScratch ds;
    dc::computeGeodesicField(traversable, geo, robots, dc::DistanceMode::Octile, field, gs);
    dc::computeDirectionField(blocking, geo, robots, field, directions, ds);
    dc::partitionFrontiers(belief.frontierCells(), field.owner, robot_count, partition);
  }
  dc::TeamView view() const {
    return dc::TeamView{truth.geometry, belief, traversable, blocking, field, directions,
                        partition, robots, headings, 0.1, 2.0};
  }
};

void BM_StrategyDecide(benchmark::State& state) {
  const char* names[] = {"mindist", "discoverage", "coordinated"};
  const World world(static_cast<int>(state.range(1)));
  auto strategy = dc::makeStrategy(names[state.range(0)], {}).value();
  std::vector<dc::Decision> decisions(world.robots.size());
  const dc::TeamView view = world.view();
  strategy->decide(view, decisions);  // grow the buffers
  for (auto _ : state) {
    strategy->decide(view, decisions);
    benchmark::DoNotOptimize(decisions.data());
  }
  state.SetLabel(names[state.range(0)]);
  state.counters["frontier_cells"] = world.partition.total();
  state.counters["reached_cells"] = static_cast<double>(world.field.order.size());
}
BENCHMARK(BM_StrategyDecide)
    ->ArgsProduct({{0, 1, 2}, {1, 4, 8}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
