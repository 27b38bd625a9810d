#include "discoverage/render/scenes.hpp"

#include <cassert>

namespace dc::render {
namespace {

MapScene baseScene(const Simulation& sim, const BeliefMap& belief, const GeodesicField& field) {
  MapScene scene;
  scene.belief = &belief;
  scene.truth = &sim.truth().cells;
  // Before the first step no partition has been computed yet.
  if (field.owner.width() == belief.geometry().width &&
      field.owner.height() == belief.geometry().height)
    scene.owner = &field.owner;
  scene.robot_count = static_cast<int>(sim.robots().size());
  scene.sensor_range = sim.config().sensor_range;
  scene.robot_radius = sim.config().robot_radius;
  return scene;
}

}  // namespace

MapScene simulationScene(const Simulation& sim) {
  MapScene scene = baseScene(sim, sim.belief(), sim.field());
  scene.trajectory = sim.trajectory();
  return scene;
}

MapScene replayedScene(const ReplayedState& state, const Simulation& sim) {
  assert(state.iteration >= 0 && state.iteration <= sim.iteration());
  MapScene scene = baseScene(sim, state.belief, state.field);
  const std::size_t n = sim.robots().size();
  scene.trajectory = std::span<const RobotState>(
      sim.trajectory().data(), (static_cast<std::size_t>(state.iteration) + 1) * n);
  return scene;
}

}  // namespace dc::render
