#pragma once
// A hand-drawn belief plus the shared fields the simulator hands to a strategy, for the strategy
// tests.

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string_view>
#include <vector>

#include "discoverage/core/sensor.hpp"
#include "discoverage/explore/registry.hpp"
#include "discoverage/explore/strategy.hpp"
#include "test_maps.hpp"

namespace dc::test {

// A belief plus the shared fields the simulator would hand to a strategy. Rows top first:
// '.' known free, '#' known obstacle, '?' unknown, 'R' a robot on known free (robots are numbered
// in reading order, top row first).
struct Scene {
  GridGeometry geo;
  BeliefMap belief;
  std::vector<Vec2> robots;
  std::vector<double> headings;
  Grid<std::uint8_t> traversable, blocking;
  GeodesicField field;
  GeodesicScratch gs;
  DirectionField dirs;
  DirectionScratch ds;
  FrontierPartition part;
  double sensor_range = 3.0;  // [m]

  Scene() = default;
  explicit Scene(const std::vector<std::string_view>& rows) {
    const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
    geo = GridGeometry{w, h, 1.0, {0.0, 0.0}};
    belief = BeliefMap(geo, 0.0);
    for (int r = 0; r < h; ++r) {
      if (static_cast<int>(rows[static_cast<std::size_t>(r)].size()) != w) {
        ADD_FAILURE() << "scene row " << r << " has " << rows[static_cast<std::size_t>(r)].size()
                      << " cells, the first row " << w;
        return;
      }
    }
    for (int r = 0; r < h; ++r)
      for (int x = 0; x < w; ++x) {
        const int i = geo.index({x, h - 1 - r});
        const char c = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)];
        if (c == '#') belief.observe(i, Knowledge::Obstacle);
        if (c == '.' || c == 'R') belief.observe(i, Knowledge::Free);
        if (c == 'R') robots.push_back(geo.cellCentre(i));
      }
    compute();
  }
  /// The fields as the simulator computes them; `stop` bounds the search (complete by default).
  void compute(const GeodesicStop& stop = {}) {
    headings.assign(robots.size(), 0.0);
    traversable = belief.traversable();
    blocking.reset(geo.width, geo.height);
    for (int i = 0; i < blocking.size(); ++i) blocking[i] = traversable[i] ? 0 : 1;
    computeGeodesicField(traversable, geo, robots, DistanceMode::Octile, field, gs, stop);
    computeDirectionField(blocking, geo, robots, field, dirs, ds);
    partitionFrontiers(belief.frontierCells(), field.owner, static_cast<int>(robots.size()), part);
  }
  /// The bounded fields a strategy's demand gives, as the simulator's team planner bounds them.
  void computeBounded(const FieldDemand& demand) {
    compute({belief.frontierCells(), demand.factor, demand.marginFor(sensor_range)});
  }
  TeamView view() const {
    return TeamView{geo, belief, traversable, blocking, field, dirs, part, robots, headings, 0.5,
                    sensor_range};
  }
};

inline std::vector<Decision> decide(Strategy& s, const Scene& scene) {
  std::vector<Decision> d(scene.robots.size());
  s.decide(scene.view(), d);
  return d;
}

inline std::unique_ptr<Strategy> make(std::string_view name, const ParameterOverrides& o = {}) {
  auto b = makeStrategy(name, o);
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
  return std::move(b).value();
}

/// A scene on a seeded random w x h map at 0.1 m cells (18 % obstacles): `robots` robots on
/// random free cell centres, each having sensed once with range `range` [m], followed by
/// `extra_looks` looks from random known free cells (an exploration in progress).
inline Scene randomSensedScene(unsigned map_seed, std::mt19937& rng, int robots, int w = 24,
                               int h = 18, double range = 0.6, int extra_looks = 0) {
  TruthMap truth{GridGeometry{w, h, 0.1, {0.0, 0.0}}, Grid<Truth>(w, h, Truth::Free)};
  const auto mask = randomMask(w, h, 0.18, map_seed);
  for (int i = 0; i < mask.size(); ++i) truth.cells[i] = mask[i] ? Truth::Obstacle : Truth::Free;
  const Grid<std::uint8_t> truth_blocking = blockingMask(truth);
  Scene scene;
  scene.sensor_range = range;
  scene.geo = truth.geometry;
  scene.belief = BeliefMap(truth.geometry, 0.0);
  SensorScratch ss;
  std::uniform_int_distribution<int> cell(0, w * h - 1);
  for (int k = 0; k < robots; ++k) {
    int c = cell(rng);
    while (mask[c]) c = cell(rng);
    scene.robots.push_back(truth.geometry.cellCentre(c));
    sense(truth, truth_blocking, scene.robots.back(), range, scene.belief, ss);
  }
  for (int k = 0; k < extra_looks; ++k) {
    int c = cell(rng);
    while (scene.belief.at(c) != Knowledge::Free) c = cell(rng);
    sense(truth, truth_blocking, truth.geometry.cellCentre(c), range, scene.belief, ss);
  }
  scene.compute();
  return scene;
}

}  // namespace dc::test
