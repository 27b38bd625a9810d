#include "discoverage/study/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "test_maps.hpp"

namespace dc {
namespace {

TruthMap room() {
  return test::drawTruth(
      {"##########", "#....#...#", "#....#...#", "#........#", "#....#...#", "##########"}, 0.25);
}

SweepSpec tinySpec() {
  SweepSpec s;
  s.maps = {"a", "b"};
  s.strategies = {{"mindist", "mindist", {}},
                  {"discoverage(theta=0.3)", "discoverage", {{"theta", 0.3}}}};
  s.team_sizes = {1, 2};
  s.ranges = {0.5, 1};
  s.speeds = {0.1};
  s.starts = 3;
  s.seed = 11;
  return s;
}

TEST(Batch, ExpandsInTheDocumentedOrderWithStableIds) {
  const SweepSpec s = tinySpec();
  const std::vector<RunSpec> runs = expandSweep(s);
  ASSERT_EQ(runs.size(), sweepSize(s));
  ASSERT_EQ(runs.size(), 2u * 2 * 3 * 2 * 2 * 1);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
  EXPECT_EQ(runs[0].id, "a_n1_s0_mindist_r0.5_v0.1");
  EXPECT_EQ(runs[1].id,
            "a_n1_s0_mindist_r1_v0.1");  // range innermost but one (speed has one value)
  EXPECT_EQ(runs[2].id, "a_n1_s0_discoverage-theta=0.3_r0.5_v0.1");
  EXPECT_EQ(runs[4].id, "a_n1_s1_mindist_r0.5_v0.1");
  EXPECT_EQ(runs[12].id, "a_n2_s0_mindist_r0.5_v0.1");
  EXPECT_EQ(runs.back().id, "b_n2_s2_discoverage-theta=0.3_r1_v0.1");
  std::set<std::string> ids;
  for (const RunSpec& r : runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), runs.size());
}

TEST(Batch, StartSeedsDependOnMapTeamAndStartOnly) {
  const SweepSpec s = tinySpec();
  std::map<std::tuple<int, int, int>, std::uint64_t> seeds;
  for (const RunSpec& r : expandSweep(s)) {
    const auto [it, inserted] = seeds.try_emplace({r.map, r.team, r.start}, r.seed);
    EXPECT_EQ(it->second, r.seed) << r.id;  // same across strategies, ranges, speeds
  }
  std::set<std::uint64_t> distinct;
  for (const auto& [key, seed] : seeds) distinct.insert(seed);
  EXPECT_EQ(distinct.size(), seeds.size());
  // Adding a strategy or a map does not move the seeds of existing runs.
  SweepSpec bigger = s;
  bigger.maps.insert(bigger.maps.begin(), "c");
  bigger.strategies.push_back({"discoverage", "discoverage", {}});
  EXPECT_EQ(startSeed(11, "a", 2, 1), seeds.at({0, 1, 1}));
  for (const RunSpec& r : expandSweep(bigger)) {
    if (r.map == 1) {
      EXPECT_EQ(r.seed, seeds.at({0, r.team, r.start}));
    }
  }
}

TEST(Batch, ShardsCoverEveryRunExactlyOnce) {
  const std::vector<RunSpec> runs = expandSweep(tinySpec());
  for (const int n : {1, 2, 3, 5, 7, 48, 100}) {
    std::map<std::string, int> seen;
    std::size_t largest = 0, smallest = runs.size();
    for (int k = 1; k <= n; ++k) {
      const std::vector<RunSpec> part = shardRuns(runs, {k, n});
      largest = std::max(largest, part.size());
      smallest = std::min(smallest, part.size());
      for (const RunSpec& r : part) ++seen[r.id];
    }
    EXPECT_EQ(seen.size(), runs.size()) << n;
    for (const auto& [id, count] : seen) EXPECT_EQ(count, 1) << id << " in " << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n;  // round robin: balanced
  }
}

TEST(Batch, ParsesShards) {
  ASSERT_TRUE(parseShard("2/8"));
  EXPECT_EQ(parseShard("2/8")->k, 2);
  EXPECT_EQ(parseShard("2/8")->n, 8);
  for (const char* bad : {"0/3", "4/3", "3", "1/0", "a/b", "1/2/3", "-1/2", "", "1/ 2"})
    EXPECT_FALSE(parseShard(bad)) << bad;
}

TEST(Batch, PairedRunsShareStartsAndRunsAreDeterministic) {
  SweepSpec s = tinySpec();
  s.maps = {"a"};
  const std::vector<TruthMap> maps = {room()};
  const std::vector<RunSpec> runs = expandSweep(s);
  std::vector<RunResult> first, second;
  runBatch(s, runs, maps, 1, [&](RunResult&& r) { first.push_back(std::move(r)); });
  runBatch(s, runs, maps, 3, [&](RunResult&& r) { second.push_back(std::move(r)); });
  ASSERT_EQ(first.size(), runs.size());
  ASSERT_EQ(second.size(), runs.size());
  std::map<std::string, const RunResult*> by_id;
  for (const RunResult& r : second) by_id[r.record.id] = &r;
  std::map<std::pair<int, int>, std::vector<Vec2>> starts;
  for (const RunResult& a : first) {
    const RunResult& b = *by_id.at(a.record.id);
    EXPECT_EQ(a.curve, b.curve) << a.record.id;
    EXPECT_EQ(a.record.iterations_to, b.record.iterations_to);
    EXPECT_EQ(a.record.path_length_m, b.record.path_length_m);
    EXPECT_EQ(a.record.outcome, b.record.outcome);
    EXPECT_NE(a.record.outcome, RunOutcome::InvalidStart);
    EXPECT_EQ(static_cast<int>(a.record.starts.size()), a.record.team_size);
    EXPECT_EQ(a.curve.size(), static_cast<std::size_t>(a.record.iterations) + 1);
    if (a.record.outcome == RunOutcome::Complete) {
      EXPECT_GE(a.record.iterations_to[4], a.record.iterations_to[3]);  // complete runs reach 100 %
      EXPECT_LE(a.record.iterations_to[4], a.record.iterations);
    }
    const auto [it, inserted] =
        starts.try_emplace({a.record.team_size, a.record.start}, a.record.starts);
    if (!inserted) {
      ASSERT_EQ(it->second.size(), a.record.starts.size());
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        EXPECT_EQ(it->second[i].x, a.record.starts[i].x);
        EXPECT_EQ(it->second[i].y, a.record.starts[i].y);
      }
    }
  }
}

TEST(Batch, TooFewFreeCellsIsRecordedNotSimulated) {
  SweepSpec s = tinySpec();
  s.maps = {"tiny"};
  s.team_sizes = {5};
  s.starts = 1;
  const std::vector<TruthMap> maps = {test::drawTruth({"#####", "#..##", "#####"})};
  const std::vector<RunSpec> runs = expandSweep(s);
  std::vector<RunResult> out;
  runBatch(s, runs, maps, 2, [&](RunResult&& r) { out.push_back(std::move(r)); });
  ASSERT_EQ(out.size(), runs.size());
  for (const RunResult& r : out) {
    EXPECT_EQ(r.record.outcome, RunOutcome::InvalidStart);
    EXPECT_TRUE(r.curve.empty());
  }
}

TEST(Batch, SinkFailureStopsTheBatchAndIsRethrown) {
  SweepSpec s = tinySpec();
  s.maps = {"a"};
  const std::vector<TruthMap> maps = {room()};
  const std::vector<RunSpec> runs = expandSweep(s);
  int calls = 0;
  EXPECT_THROW(runBatch(s, runs, maps, 2,
                        [&](RunResult&&) {
                          ++calls;
                          throw std::runtime_error("disk full");
                        }),
               std::runtime_error);
  EXPECT_EQ(calls, 1);
}

TEST(Batch, CoverageCheckNamesMissingDuplicatedAndUnexpectedRuns) {
  const std::vector<RunSpec> runs = expandSweep(tinySpec());
  std::vector<std::string> found;
  for (std::size_t i = 1; i < runs.size(); ++i) found.push_back(runs[i].id);
  found.push_back(runs[5].id);
  found.push_back("nope");
  const CoverageCheck c = checkCoverage(runs, found);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.missing, std::vector<std::string>{runs[0].id});
  EXPECT_EQ(c.duplicated, std::vector<std::string>{runs[5].id});
  EXPECT_EQ(c.unexpected, std::vector<std::string>{"nope"});
  found.clear();
  for (const RunSpec& r : runs) found.push_back(r.id);
  EXPECT_TRUE(checkCoverage(runs, found).ok());
}

TEST(Batch, CommunicationRangesAreAnAxisAndInfiniteRangeEqualsTheIdealRun) {
  SweepSpec s = tinySpec();
  s.maps = {"a"};
  s.strategies.resize(1);
  s.team_sizes = {2};
  s.ranges = {0.5};
  s.starts = 1;
  SweepSpec limited = s;
  limited.base.comm.model = CommModel::Limited;
  limited.comm_ranges = {std::numeric_limits<double>::infinity(), 0.0};
  const std::vector<TruthMap> maps = {room()};
  const std::vector<RunSpec> runs = expandSweep(limited);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, "a_n2_s0_mindist_r0.5_v0.1_cinf_l0_d0");
  EXPECT_EQ(runs[1].id, "a_n2_s0_mindist_r0.5_v0.1_c0_l0_d0");
  std::map<std::string, RunResult> by_id;
  runBatch(limited, runs, maps, 1, [&](RunResult&& r) { by_id.emplace(r.record.id, std::move(r)); });
  std::vector<RunResult> ideal;
  runBatch(s, expandSweep(s), maps, 1, [&](RunResult&& r) { ideal.push_back(std::move(r)); });
  ASSERT_EQ(ideal.size(), 1u);
  const RunRecord& unlimited = by_id.at(runs[0].id).record;
  const RunRecord& deaf = by_id.at(runs[1].id).record;
  EXPECT_EQ(unlimited.comm_model, CommModel::Limited);
  EXPECT_TRUE(std::isinf(unlimited.comm_range));
  EXPECT_EQ(deaf.comm_range, 0.0);
  EXPECT_EQ(ideal[0].record.comm_model, CommModel::Ideal);
  EXPECT_EQ(by_id.at(runs[0].id).curve, ideal[0].curve);  // unlimited links: the ideal run
  EXPECT_EQ(unlimited.team_known_iteration, ideal[0].record.team_known_iteration);
  EXPECT_EQ(ideal[0].record.team_known_iteration, ideal[0].record.iterations_to[3]);
  EXPECT_GT(unlimited.messages_sent, 0);
  EXPECT_EQ(deaf.messages_sent, 0);  // nobody is ever in range
  for (const RunRecord* r : {&unlimited, &deaf}) {
    EXPECT_EQ(r->starts.size(), ideal[0].record.starts.size());  // paired: same starts
    if (r->team_known_iteration >= 0) {
      EXPECT_GE(r->team_known_iteration, r->iterations_to[3]);
    }
  }
}

}  // namespace
}  // namespace dc
