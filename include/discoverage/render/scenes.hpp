#pragma once
// Map scenes of a simulation, for renderMap: its current state, or an earlier iteration of its
// run rebuilt with replayState (include/discoverage/sim/replay.hpp).

#include <vector>

#include "discoverage/render/map_picture.hpp"
#include "discoverage/sim/replay.hpp"
#include "discoverage/sim/simulation.hpp"
#include "discoverage/sim/team_knowledge.hpp"

namespace dc::render {

/// The current state of `sim`: belief, truth (void cells), the partition of the most recent step
/// (when one was computed), the whole trajectory, sensing range and robot radius. The scene
/// refers into `sim`, which must outlive it.
MapScene simulationScene(const Simulation& sim);

/// The state after iteration `state.iteration` of `sim`'s run (state from replayState on sim's
/// truth, config and trajectory): the replayed belief and partition, the trajectory up to that
/// iteration. Refers into both, which must outlive it. Contract: state.iteration <=
/// sim.iteration().
MapScene replayedScene(const ReplayedState& state, const Simulation& sim);

/// The communication marks of a `limited` run's knowledge at its latest exchange: the direct
/// links (each pair once, a < b, in index order) and, for `robot` >= 0, what that robot last
/// heard of every other robot it has heard of (in robot order; age = latestIteration() - sent_at,
/// forgotten when older than forgetAfterIterations()). Point MapScene::links / heard at them.
struct CommMarks {
  std::vector<RobotLink> links;
  std::vector<HeardMark> heard;
};
CommMarks commMarks(const TeamKnowledge& knowledge, int robot);

/// Points `scene` at a limited run's communication: `marks`' links (when `links`) and last heard
/// positions, and for `own_map` >= 0 that robot's own map instead of the union, without the
/// partition tint (the union's partition is not the robot's). `knowledge` and `marks` must
/// outlive the scene. Contract: own_map < knowledge.robotCount().
void showCommunication(MapScene& scene, const TeamKnowledge& knowledge, const CommMarks& marks,
                       int own_map, bool links);

}  // namespace dc::render
