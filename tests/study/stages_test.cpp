#include "discoverage/study/stages.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "discoverage/sim/experiment.hpp"
#include "test_maps.hpp"

namespace dc {
namespace {

std::vector<IterationMetrics> metricsOf(const std::vector<int>& unemployed) {
  std::vector<IterationMetrics> m(unemployed.size());
  for (std::size_t k = 0; k < m.size(); ++k) {
    m[k].iteration = static_cast<int>(k);
    m[k].unemployed_robots = unemployed[k];
  }
  return m;
}

// Two robots; robot `who` is covering wherever unemployed[k] > 0.
std::vector<RobotState> trajectoryOf(const std::vector<int>& unemployed, int who) {
  std::vector<RobotState> t(unemployed.size() * 2);
  for (std::size_t k = 0; k < unemployed.size(); ++k)
    for (int r = 0; r < 2; ++r)
      t[k * 2 + r].mode =
          (k > 0 && (unemployed[k] == 0 || r != who)) ? RobotMode::Explore : RobotMode::Cover;
  return t;
}

TEST(LongestUnemployment, PicksTheLongestClosedStretchBeforeTheLimit) {
  //                                   0  1  2  3  4  5  6  7  8  9 10 11
  const auto m = metricsOf({0, 1, 1, 0, 1, 1, 1, 0, 2, 2, 2, 2});
  const UnemploymentStretch s = longestUnemployment(m, 12);
  EXPECT_EQ(s.first, 4);  // the open stretch 8..11 has no end and is left out
  EXPECT_EQ(s.last, 6);
  EXPECT_EQ(s.length(), 3);
  // Only iterations before the limit count: 4..6 is cut off at 6 and still open there.
  EXPECT_EQ(longestUnemployment(m, 6).first, 1);
  EXPECT_EQ(longestUnemployment(m, 6).last, 2);
  EXPECT_EQ(longestUnemployment(metricsOf({0, 0, 0}), 3).first, -1);
  EXPECT_EQ(longestUnemployment(metricsOf({0, 0, 0}), 3).length(), 0);
  // Ties go to the earlier stretch.
  EXPECT_EQ(longestUnemployment(metricsOf({0, 1, 0, 1, 0}), 5).first, 1);
}

TEST(PickStages, InitialUnemploymentDoneFinal) {
  const std::vector<int> u = {0, 0, 1, 1, 1, 0, 0, 2, 2, 2};
  const auto m = metricsOf(u);
  const auto t = trajectoryOf(u, 1);
  const std::vector<Stage> s = pickStages(m, t, 2, 7);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].kind, StageKind::Initial);
  EXPECT_EQ(s[0].iteration, 0);
  EXPECT_EQ(s[1].kind, StageKind::UnemployedBegins);
  EXPECT_EQ(s[1].iteration, 2);
  EXPECT_EQ(s[1].unemployed, std::vector<int>{1});
  EXPECT_EQ(s[2].kind, StageKind::UnemployedEnds);
  EXPECT_EQ(s[2].iteration, 5);
  EXPECT_TRUE(s[2].unemployed.empty());
  EXPECT_EQ(s[3].kind, StageKind::ExplorationDone);
  EXPECT_EQ(s[3].iteration, 7);
  EXPECT_EQ(s[4].kind, StageKind::Final);
  EXPECT_EQ(s[4].iteration, 9);
  EXPECT_EQ(stageCaption(s[0]), "iteration 0: start");
  EXPECT_EQ(stageCaption(s[1]), "iteration 2: robot 2 unemployed");
  EXPECT_EQ(stageCaption(s[2]), "iteration 5: every robot exploring again");
  EXPECT_EQ(stageCaption(s[3]), "iteration 7: exploration complete");
  EXPECT_EQ(stageCaption(s[4]), "iteration 9: final coverage configuration");
}

TEST(PickStages, CompletionAtTheEndIsTheFinalStageAndNoUnemploymentIsSkipped) {
  const std::vector<int> u = {0, 0, 0, 0};
  const std::vector<Stage> s = pickStages(metricsOf(u), trajectoryOf(u, 0), 2, 3);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].kind, StageKind::Initial);
  EXPECT_EQ(s[1].kind, StageKind::Final);
  EXPECT_EQ(s[1].iteration, 3);
  // A run that never completes: initial and final only.
  const std::vector<Stage> open = pickStages(metricsOf(u), trajectoryOf(u, 0), 2, -1);
  ASSERT_EQ(open.size(), 2u);
  // A single-iteration run: one picture.
  EXPECT_EQ(pickStages(metricsOf({0}), trajectoryOf({0}, 0), 2, -1).size(), 1u);
}

TEST(RunToEnd, SimulatesAndReportsConfigurationErrors) {
  const TruthMap truth = test::drawTruth(
      {
          "##########",
          "#........#",
          "#...##...#",
          "#........#",
          "##########",
      },
      0.1);
  SimConfig c;
  c.sensor_range = 0.3;
  c.starts = {{0.15, 0.15}};
  const Result<FinishedRun> finished = runToEnd(truth, c);
  ASSERT_TRUE(finished.ok()) << finished.error().message;
  const FinishedRun& run = finished.value();
  ASSERT_TRUE(run.sim);
  EXPECT_EQ(run.sim->status(), RunStatus::Complete);
  EXPECT_GE(run.wall_time_s, 0.0);

  c.starts = {{0.45, 0.25}};  // inside the block
  EXPECT_NE(runToEnd(truth, c).error().message.find("obstacle"), std::string::npos);
  c.starts.clear();
  c.robot_count = 2;
  const Result<std::vector<Vec2>> a = resolveStarts(truth, c), b = resolveStarts(truth, c);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().size(), 2u);
  EXPECT_EQ(a.value()[0].x, b.value()[0].x);  // seeded: the same starts twice
  c.strategy = "nope";
  EXPECT_FALSE(runToEnd(truth, c).ok());
  c.strategy = "discoverage";
  c.speed = 0.0;
  EXPECT_NE(runToEnd(truth, c).error().message.find("speed"), std::string::npos);
}

}  // namespace
}  // namespace dc
