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

CommMarks commMarks(const TeamKnowledge& knowledge, int robot) {
  const int n = knowledge.robotCount();
  assert(robot < n);
  CommMarks marks;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (knowledge.directLink(a, b)) marks.links.push_back({a, b});
  if (robot < 0) return marks;
  for (int o = 0; o < n; ++o) {
    if (o == robot) continue;
    const HeardPose& p = knowledge.heard(robot, o);
    if (p.sent_at < 0) continue;
    const int age = knowledge.latestIteration() - p.sent_at;
    marks.heard.push_back({o, p.position, age, age > knowledge.forgetAfterIterations()});
  }
  return marks;
}

void showCommunication(MapScene& scene, const TeamKnowledge& knowledge, const CommMarks& marks,
                       int own_map, bool links) {
  assert(own_map < knowledge.robotCount());
  if (links) scene.links = marks.links;
  scene.heard = marks.heard;
  if (own_map < 0) return;
  scene.belief = &knowledge.map(own_map);
  scene.owner = nullptr;
}

}  // namespace dc::render
