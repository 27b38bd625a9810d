// A steady-state iteration performs no heap allocation: this executable replaces the global
// operator new/delete with counting versions, warms a simulation up and counts the allocations of
// the next iterations. The only allowed ones are the amortised growth of the recorded history
// (metrics and trajectory rows, one per iteration, kept for the outputs): an iteration may
// allocate only when one of those two vectors changed capacity in it. Checked strictly on a fully
// explored map (coverage steady state); while exploring, buffers that follow the growing known
// area may still grow now and then, which is bounded loosely.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "discoverage/sim/simulation.hpp"
#include "test_maps.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace dc {
namespace {

TruthMap blocksMap() {
  TruthMap t{GridGeometry{80, 60, 0.1, {0.0, 0.0}}, Grid<Truth>(80, 60, Truth::Free)};
  const auto m = test::randomMask(80, 60, 0.08, 21);
  for (int i = 0; i < m.size(); ++i) t.cells[i] = m[i] ? Truth::Obstacle : Truth::Free;
  for (int x = 0; x < 80; ++x) t.cells.at(x, 0) = t.cells.at(x, 59) = Truth::Obstacle;
  for (int y = 0; y < 60; ++y) t.cells.at(0, y) = t.cells.at(79, y) = Truth::Obstacle;
  return t;
}

void expectNoSteadyStateAllocation(const char* strategy, bool explored) {
  const TruthMap truth = blocksMap();
  SimConfig c;
  c.strategy = strategy;
  c.sensor_range = 1.0;
  c.coverage_iterations = 1000;
  std::mt19937_64 rng(4);
  Simulation sim(truth, c, randomStarts(truth, 3, 0.0, rng), makeStrategy(strategy, {}).value());
  if (explored) sim.revealAll();
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(sim.step());
  int unexplained = 0;
  for (int k = 0; k < 100; ++k) {
    const std::size_t h = sim.history().capacity(), t = sim.trajectory().capacity();
    const long before = g_allocations.load();
    if (!sim.step()) break;
    const long count = g_allocations.load() - before;
    const bool grew = sim.history().capacity() != h || sim.trajectory().capacity() != t;
    if (count > 0 && !(grew && count <= 2)) ++unexplained;
  }
  if (explored) {
    EXPECT_EQ(unexplained, 0) << strategy << " explored";
  } else {
    // While the known area grows, reused buffers (frontier list, change list, partition, objective
    // terms) still grow geometrically now and then; observed 6 of 100 iterations.
    EXPECT_LE(unexplained, 10) << strategy << " exploring";
  }
}

TEST(Allocation, SteadyStateIterationsDoNotAllocate) {
  for (const char* s : {"discoverage", "mindist"}) {
    expectNoSteadyStateAllocation(s, true);   // coverage fallback
    expectNoSteadyStateAllocation(s, false);  // exploring: buffers may still grow with the map
  }
}

}  // namespace
}  // namespace dc
