// Cost of own maps: one Simulation::step() of 8 DisCoverage robots exploring a 1024 x 1024 map of
// rooms (64-cell rooms, 2-cell walls, one 8-cell door per wall; 0.1 m cells, r = 2 m, v = 0.1 m),
// the first 200 iterations from seeded starts, under
//   Shared     ideal communication (one shared map, the reference)
//   Unlimited  own maps without limits (identical knowledge: one shared planner round)
//   Range5     own maps, 5 m range with line of sight (robots plan alone most of the time)
//   Range5Lossy  the same with 2 iterations latency, 30 % loss and 200 cells per link and iteration
// The target: own maps at most 3x the shared iteration.

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "discoverage/sim/simulation.hpp"

namespace {

dc::TruthMap roomGrid(int size, int room, int wall, int door) {
  dc::TruthMap t{dc::GridGeometry{size, size, 0.1, {0.0, 0.0}}, dc::Grid<dc::Truth>(size, size, dc::Truth::Free)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int rx = x % room, ry = y % room;
      const bool wall_x = rx < wall, wall_y = ry < wall;
      const bool door_x = ry >= room / 2 - door / 2 && ry < room / 2 + door / 2;
      const bool door_y = rx >= room / 2 - door / 2 && rx < room / 2 + door / 2;
      const bool border = x < wall || y < wall || x >= size - wall || y >= size - wall;
      if (border || (wall_x && !door_x) || (wall_y && !door_y) || (wall_x && wall_y))
        t.cells.at(x, y) = dc::Truth::Obstacle;
    }
  return t;
}

const dc::TruthMap& bigRooms() {
  static const dc::TruthMap map = roomGrid(1024, 64, 2, 8);
  return map;
}

void BM_OwnMapsStep(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  const dc::TruthMap& truth = bigRooms();
  dc::SimConfig c;
  c.sensor_range = 2.0;
  c.speed = 0.1;
  c.max_iterations = 1 << 30;
  c.stall_iterations = 1 << 30;
  if (mode > 0) c.comm.model = dc::CommModel::Limited;
  if (mode >= 2) {
    c.comm.range = 5.0;
    c.comm.line_of_sight = true;
  }
  if (mode == 3) {
    c.comm.latency = 2;
    c.comm.loss = 0.3;
    c.comm.bandwidth = 200;
  }
  std::mt19937_64 rng(8 * 7919u);
  std::vector<dc::Vec2> starts = dc::randomStarts(truth, 8, 0.0, rng);
  dc::Simulation sim(truth, c, std::move(starts), dc::makeStrategy("discoverage", {}).value());
  double rounds = 0.0;
  for (auto _ : state) {
    sim.step();
    if (sim.knowledge()) rounds += sim.knowledge()->plannerRounds();
  }
  state.counters["planner_rounds"] =
      sim.knowledge() ? rounds / static_cast<double>(state.iterations()) : 1.0;
  state.counters["min_own_fraction"] =
      sim.commHistory().empty() ? sim.history().back().explored_fraction : sim.commHistory().back().min_own_fraction;
}
BENCHMARK(BM_OwnMapsStep)
    ->ArgName("mode")  // 0 Shared, 1 Unlimited, 2 Range5, 3 Range5Lossy
    ->DenseRange(0, 3)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond);

}  // namespace
