#include "discoverage/control/team_planner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "discoverage/explore/mindist_strategy.hpp"

namespace dc {
namespace {

// A 20 x 3 belief whose middle row is known free and the rest unknown: frontier everywhere, and a
// belief that no round changes.
BeliefMap corridorBelief() {
  BeliefMap belief(GridGeometry{20, 3, 0.1, {0.0, 0.0}});
  for (int x = 0; x < 20; ++x) belief.observe(belief.geometry().index({x, 1}), Knowledge::Free);
  return belief;
}

// Runs the rounds (positions of robot 0 fixed, of the second view position as given) and says
// whether the second view position is in oscillation recovery after the last.
bool secondInRecovery(const std::vector<Vec2>& second, const std::vector<int>& identity_of_second) {
  const BeliefMap belief = corridorBelief();
  TeamPlanner planner(PlannerSettings{0.1, 0.3});
  MinDistStrategy strategy({});
  for (std::size_t round = 0; round < second.size(); ++round) {
    const std::vector<Vec2> positions{{0.05, 0.15}, second[round]};
    const std::vector<double> headings{0.0, 0.0};
    planner.computeFields(belief, positions, headings, strategy, false);
    std::vector<Decision> decisions(2);
    const std::vector<int> ids{0, identity_of_second.empty() ? 1 : identity_of_second[round]};
    planner.decide(strategy, decisions, nullptr,
                   identity_of_second.empty() ? std::span<const int>{} : std::span<const int>(ids));
  }
  return planner.recovering(1);
}

const std::vector<Vec2> kThereAndBack{{1.05, 0.15}, {1.15, 0.15}, {1.05, 0.15}};

TEST(TeamPlannerOscillations, ARobotBackWhereItWasTwoRoundsAgoIsCycling) {
  EXPECT_TRUE(secondInRecovery(kThereAndBack, {}));
  EXPECT_TRUE(secondInRecovery(kThereAndBack, {1, 1, 1}));
  EXPECT_FALSE(secondInRecovery({{1.05, 0.15}, {1.15, 0.15}, {1.25, 0.15}}, {1, 1, 1}));
}

// A unicycle turns in place between its drives: rounds without a move do not push the position it
// comes back to out of the remembered moves.
TEST(TeamPlannerOscillations, TurnsInPlaceBetweenTheMovesStillMakeACycle) {
  std::vector<Vec2> rounds;
  for (const Vec2 p : {Vec2{1.05, 0.15}, Vec2{1.15, 0.15}, Vec2{1.05, 0.15}})
    for (int turn = 0; turn < kOscillationWindow; ++turn) rounds.push_back(p);
  EXPECT_TRUE(secondInRecovery(rounds, {}));
}

// Drives that are not exactly opposite make a cycle creep; within kOscillationTolerance steps it
// is one, a step farther on it is progress.
TEST(TeamPlannerOscillations, ACycleThatCreepsByLessThanTheToleranceIsOne) {
  const double creep = 0.5 * kOscillationTolerance * 0.1;
  EXPECT_TRUE(secondInRecovery({{1.05, 0.15}, {1.15, 0.15}, {1.05 + creep, 0.15}}, {}));
  EXPECT_FALSE(secondInRecovery({{1.05, 0.15}, {1.15, 0.15}, {1.05 + 4 * creep, 0.15}}, {}));
}

// Under limited communication the second view position holds whichever robot was heard: robot 3
// now standing where robot 1 stood two rounds ago is no cycle.
TEST(TeamPlannerOscillations, AnotherRobotWhereOneStoodIsNoCycle) {
  EXPECT_FALSE(secondInRecovery(kThereAndBack, {1, 2, 3}));
  EXPECT_FALSE(secondInRecovery(kThereAndBack, {1, 2, 1}));
}

}  // namespace
}  // namespace dc
