#include "discoverage/io/batch_output.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <set>
#include <unordered_set>

#include "discoverage/io/atomic_file.hpp"
#include "discoverage/io/batch_report.hpp"
#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"
#include "io_test_util.hpp"
#include "test_maps.hpp"

namespace dc::io {
namespace {

namespace fs = std::filesystem;

RunRecord sampleRecord() {
  RunRecord r;
  r.id = "office_n2_s3_discoverage-theta=0.3-sigma=1_r2_v0.1";
  r.index = 17;
  r.map = "office";
  r.strategy = "discoverage(theta=0.3,sigma=1)";  // holds a comma: quoted in the CSV
  r.strategy_name = "discoverage";
  r.dynamics = "integrator";
  r.team_size = 2;
  r.start = 3;
  r.range = 2.0;
  r.speed = 0.1;
  r.robot_radius = 0.035;
  r.seed = 18446744073709551615ULL;
  r.starts = {{1.25, 5.0}, {0.1 + 0.2, -3.5}};
  r.outcome = RunOutcome::MaxIterations;
  r.iterations = 500;
  r.iterations_to = {10, 90, 200, -1, -1};
  r.explored_fraction = 0.987654321;
  r.path_length_m = 12.3456789;
  r.unemployed_robot_iterations = 42;
  r.wall_time_s = 0.25;
  return r;
}

void expectSame(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(runsCsvRow(a), runsCsvRow(b));
  EXPECT_EQ(a.strategy, b.strategy);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.iterations_to, b.iterations_to);
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    EXPECT_EQ(a.starts[i].x, b.starts[i].x);
    EXPECT_EQ(a.starts[i].y, b.starts[i].y);
  }
}

TEST(BatchOutput, RowsRoundTrip) {
  const RunRecord r = sampleRecord();
  const std::string row = runsCsvRow(r);
  EXPECT_EQ(row.back(), '\n');
  EXPECT_EQ(std::count(row.begin(), row.end(), '\n'), 1);
  EXPECT_NE(row.find("\"discoverage(theta=0.3,sigma=1)\""), std::string::npos);
  EXPECT_NE(row.find(",90,200,,,"), std::string::npos);  // milestones never reached are empty
  const auto back = parseRunsCsvRow(std::string_view(row).substr(0, row.size() - 1));
  ASSERT_TRUE(back);
  expectSame(r, *back);
  EXPECT_FALSE(parseRunsCsvRow(std::string_view(row).substr(0, row.size() / 2)));
  EXPECT_FALSE(parseRunsCsvRow(""));
}

TEST(BatchOutput, CommunicationColumnsRoundTrip) {
  RunRecord r = sampleRecord();
  r.comm_model = CommModel::Limited;
  r.comm_loss = 0.3;
  r.comm_latency = 2;
  r.team_known_iteration = -1;
  r.messages_sent = 1234;
  std::string row = runsCsvRow(r);
  EXPECT_NE(row.find(",limited,inf,0.3,2,,1234\n"), std::string::npos) << row;
  auto back = parseRunsCsvRow(std::string_view(row).substr(0, row.size() - 1));
  ASSERT_TRUE(back);
  EXPECT_TRUE(std::isinf(back->comm_range));
  EXPECT_EQ(back->comm_model, CommModel::Limited);
  EXPECT_EQ(back->team_known_iteration, -1);
  expectSame(r, *back);
  r.comm_range = 2.5;
  r.team_known_iteration = 77;
  row = runsCsvRow(r);
  back = parseRunsCsvRow(std::string_view(row).substr(0, row.size() - 1));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->comm_range, 2.5);
  EXPECT_EQ(back->team_known_iteration, 77);
  for (const char* bad : {",limited,-1,0.3,2,77,1234", ",limited,2.5,1.5,2,77,1234",
                          ",radio,2.5,0.3,2,77,1234", ",limited,2.5,0.3,-2,77,1234"}) {
    const std::string broken = row.substr(0, row.find(",limited,")) + bad;
    EXPECT_FALSE(parseRunsCsvRow(broken)) << broken;
  }
}

TEST(BatchOutput, RunsCsvWithoutCommunicationColumnsReadsAsIdealAndResumeRewritesIt) {
  const fs::path dir = fs::temp_directory_path() / "discoverage_batch_output_test_old_format";
  fs::remove_all(dir);
  openBatchDirectory(dir, "sweep text", false);
  const std::string header = runsCsvHeader().substr(0, runsCsvHeader().find(",comm_model"));
  const std::string row = runsCsvRow(sampleRecord());
  std::string old_row = row.substr(0, row.find(",ideal,"));
  // The last 24-column value is the wall time; the rest were added with the comm columns.
  writeFileAtomic(dir / "runs.csv", header + "\n" + old_row + "\n");
  writeFileAtomic(curvePath(dir, sampleRecord().id), curveCsv(std::vector<double>{0.5}));
  const RunsTable table = readRunsCsv(dir / "runs.csv");
  EXPECT_TRUE(table.without_comm);
  ASSERT_EQ(table.records.size(), 1u);
  EXPECT_EQ(table.records[0].comm_model, CommModel::Ideal);
  EXPECT_TRUE(std::isinf(table.records[0].comm_range));
  EXPECT_EQ(table.records[0].team_known_iteration, sampleRecord().iterations_to[3]);
  const std::vector<RunRecord> kept = openBatchDirectory(dir, "sweep text", true);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(readFileText(dir / "runs.csv"), runsCsvHeader() + runsCsvRow(kept[0]));
  writeFileAtomic(dir / "runs.csv", "run_id,index,map\n");
  EXPECT_THROW(readRunsCsv(dir / "runs.csv"), InputError);
  fs::remove_all(dir);
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("discoverage_batch_output_test_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(BatchOutput, NewDirectoriesOnlyResumeWithTheSameSweep) {
  const fs::path dir = freshDir("open");
  EXPECT_TRUE(openBatchDirectory(dir, "sweep: 1\n", false).empty());
  EXPECT_EQ(readFileText(dir / "sweep.yaml"), "sweep: 1\n");
  EXPECT_EQ(readFileText(dir / "runs.csv"), runsCsvHeader());
  EXPECT_TRUE(fs::is_directory(dir / "curves"));
  EXPECT_THROW(openBatchDirectory(dir, "sweep: 1\n", false), InputError);  // never overwrite
  EXPECT_THROW(openBatchDirectory(dir, "sweep: 2\n", true), InputError);   // other sweep
  EXPECT_TRUE(openBatchDirectory(dir, "sweep: 1\n", true).empty());
  // Killed while creating the directory (before sweep.yaml): resume starts afresh.
  fs::remove(dir / "sweep.yaml");
  EXPECT_TRUE(openBatchDirectory(dir, "sweep: 3\n", true).empty());
  EXPECT_EQ(readFileText(dir / "sweep.yaml"), "sweep: 3\n");
  const fs::path other = freshDir("other");
  fs::create_directories(other);
  writeFileAtomic(other / "notes.txt", "x");
  EXPECT_THROW(openBatchDirectory(other, "sweep: 1\n", true), InputError);  // not a batch directory
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(BatchOutput, OneWriterAtATimeHoldsADirectory) {
  const fs::path dir = freshDir("lock");
  {
    const BatchLock first(dir);  // creates the directory
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_TRUE(first.held()) << first.unavailable();
    EXPECT_TRUE(openBatchDirectory(dir, "sweep: 1\n", false).empty());  // the lock leaves it empty
    try {
      const BatchLock second(dir);
      ADD_FAILURE() << "a second writer got the lock";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("another batch is writing"), std::string::npos) << e.what();
    }
  }
  const BatchLock again(dir);  // released with the first holder
  EXPECT_TRUE(openBatchDirectory(dir, "sweep: 1\n", true).empty());
  fs::remove_all(dir);
}

TEST(BatchOutput, ReadingDropsPartialAndMalformedLines) {
  const fs::path dir = freshDir("read");
  fs::create_directories(dir);
  const std::string row = runsCsvRow(sampleRecord());
  writeFileAtomic(dir / "runs.csv", runsCsvHeader() + row + "garbage\n" + row.substr(0, 30));
  const RunsTable t = readRunsCsv(dir / "runs.csv");
  EXPECT_EQ(t.records.size(), 1u);
  EXPECT_EQ(t.malformed_lines, 1);
  EXPECT_TRUE(t.partial_last_line);
  writeFileAtomic(dir / "runs.csv", "a,b\n");
  EXPECT_THROW(readRunsCsv(dir / "runs.csv"), InputError);
  fs::remove_all(dir);
}

SweepSpec tinySweep() {
  SweepSpec s;
  s.maps = {"room"};
  s.strategies = {{"mindist", "mindist", {}}, {"discoverage", "discoverage", {}}};
  s.team_sizes = {1, 2};
  s.ranges = {0.5};
  s.speeds = {0.1};
  s.starts = 3;
  return s;
}

std::vector<TruthMap> roomMaps() {
  return {test::drawTruth({"########", "#...#..#", "#......#", "#...#..#", "########"}, 0.25)};
}

// runs.csv rows without the wall time (the one column that differs between executions), sorted.
std::multiset<std::string> comparableRows(const fs::path& dir) {
  std::multiset<std::string> rows;
  for (RunRecord r : readRunsCsv(runsCsvPath(dir)).records) {
    r.wall_time_s = 0.0;
    rows.insert(runsCsvRow(r));
  }
  return rows;
}

TEST(BatchOutput, ResumeAfterACrashGivesTheSameRunsAsAnUninterruptedBatch) {
  const SweepSpec spec = tinySweep();
  const std::vector<TruthMap> maps = roomMaps();
  const std::vector<RunSpec> runs = expandSweep(spec);
  const fs::path full = freshDir("full"), crashed = freshDir("crashed");
  openBatchDirectory(full, "sweep\n", false);
  runBatch(spec, runs, maps, 2, [&](RunResult&& r) { appendRun(full, r); });

  // A crashed batch: every run done, then a torn last row, two lost curve files, an orphan curve.
  openBatchDirectory(crashed, "sweep\n", false);
  runBatch(spec, runs, maps, 2, [&](RunResult&& r) { appendRun(crashed, r); });
  std::string text = readFileText(runsCsvPath(crashed));
  text.resize(text.size() - 20);
  writeFileAtomic(runsCsvPath(crashed), text);
  const std::vector<RunRecord> before = readRunsCsv(runsCsvPath(crashed)).records;
  ASSERT_GE(before.size(), 3u);
  fs::remove(curvePath(crashed, before[0].id));
  fs::remove(curvePath(crashed, before[2].id));

  int repaired = 0;
  const std::vector<RunRecord> done = openBatchDirectory(crashed, "sweep\n", true, &repaired);
  EXPECT_EQ(repaired, 3);  // the torn row and the two rows without curves
  EXPECT_EQ(done.size(), runs.size() - 3);
  EXPECT_EQ(readRunsCsv(runsCsvPath(crashed)).records.size(), done.size());  // repaired on disk
  std::unordered_set<std::string> done_ids;
  for (const RunRecord& r : done) done_ids.insert(r.id);
  std::vector<RunSpec> todo;
  for (const RunSpec& r : runs)
    if (!done_ids.count(r.id)) todo.push_back(r);
  EXPECT_EQ(todo.size(), 3u);
  runBatch(spec, todo, maps, 2, [&](RunResult&& r) { appendRun(crashed, r); });

  EXPECT_EQ(comparableRows(crashed), comparableRows(full));
  for (const RunSpec& r : runs)
    EXPECT_EQ(readFileText(curvePath(crashed, r.id)), readFileText(curvePath(full, r.id))) << r.id;
  // A finished batch resumed again has nothing to do.
  EXPECT_EQ(openBatchDirectory(crashed, "sweep\n", true, &repaired).size(), runs.size());
  EXPECT_EQ(repaired, 0);

  // Merging two halves gives the same rows, in run order.
  const fs::path merged = freshDir("merged");
  std::vector<RunRecord> records = readRunsCsv(runsCsvPath(full)).records;
  const std::vector<fs::path> sources(records.size(), full);
  writeMergedDirectory(merged, "sweep\n", records, sources);
  const std::vector<RunRecord> m = readRunsCsv(runsCsvPath(merged)).records;
  ASSERT_EQ(m.size(), runs.size());
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].index, i);
  EXPECT_EQ(comparableRows(merged), comparableRows(full));
  EXPECT_THROW(writeMergedDirectory(merged, "sweep\n", records, sources), InputError);
  for (const fs::path& d : {full, crashed, merged}) fs::remove_all(d);
}

TEST(BatchOutput, CurveFilesHoldOneFractionPerIteration) {
  EXPECT_EQ(curveCsv(std::vector<double>{0.25, 0.5, 1.0}), "explored_fraction\n0.25\n0.5\n1\n");
}

TEST(BatchOutput, CurveFilesReadBack) {
  test::ScratchDir dir;
  const std::vector<double> curve = {0.0, 0.1 + 0.2, 1.0 / 3.0, 1.0};
  writeFileAtomic(dir / "c.csv", curveCsv(curve));
  EXPECT_EQ(readCurveCsv(dir / "c.csv"), curve);
  test::writeFile(dir / "empty.csv", "explored_fraction\n");
  EXPECT_TRUE(readCurveCsv(dir / "empty.csv").empty());
  test::writeFile(dir / "no_newline.csv", "explored_fraction\n0.5\n0.75");
  EXPECT_EQ(readCurveCsv(dir / "no_newline.csv"), (std::vector<double>{0.5, 0.75}));
}

TEST(BatchOutput, MalformedCurvesNameFileAndLine) {
  test::ScratchDir dir;
  test::writeFile(dir / "text.csv", "explored_fraction\n0.5\nabc\n");
  test::expectInputError([&] { readCurveCsv(dir / "text.csv"); },
                         {"text.csv:3:1:", "iteration 1", "'abc'"});
  test::writeFile(dir / "range.csv", "explored_fraction\n1.5\n");
  test::expectInputError([&] { readCurveCsv(dir / "range.csv"); }, {"range.csv:2:1:", "[0, 1]"});
  test::writeFile(dir / "blank.csv", "explored_fraction\n0.5\n\n0.6\n");
  test::expectInputError([&] { readCurveCsv(dir / "blank.csv"); }, {"blank.csv:3:1:"});
  test::writeFile(dir / "header.csv", "fraction\n0.5\n");
  test::expectInputError([&] { readCurveCsv(dir / "header.csv"); }, {"header.csv:1:1:", "header"});
  test::writeFile(dir / "zero.csv", "");
  test::expectInputError([&] { readCurveCsv(dir / "zero.csv"); }, {"zero.csv", "empty"});
  test::expectInputError([&] { readCurveCsv(dir / "missing.csv"); }, {"missing.csv"});
}

TEST(BatchReport, PlotFileNamesAreSafeAndUnique) {
  std::vector<PlotGroup> groups(4);
  groups[0].map = "two-rooms";
  groups[0].team_size = 2;
  groups[0].range = 0.4;
  groups[0].speed = 0.1;
  groups[1] = groups[0];
  groups[1].team_size = 1;
  groups[2] = groups[0];
  groups[2].map = "../evil/map";  // not from the sweep parser, but runs.csv can hold anything
  groups[3] = groups[2];
  groups[3].map = ".._evil_map";  // the same slug after replacing
  const std::vector<ReportPlotLinks> l = reportPlotLinks(groups);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].coverage, "plots/coverage_two-rooms_n2_r0.4_v0.1.png");
  EXPECT_EQ(l[0].box99, "plots/box99_two-rooms_n2_r0.4_v0.1.png");
  EXPECT_EQ(l[0].heading, "two-rooms, 2 robots, r = 0.4 m, v = 0.1 m/iteration");
  EXPECT_EQ(l[1].heading, "two-rooms, 1 robot, r = 0.4 m, v = 0.1 m/iteration");
  EXPECT_EQ(l[2].coverage, "plots/coverage_-.-evil-map_n2_r0.4_v0.1.png");
  EXPECT_EQ(l[3].coverage, "plots/coverage_-.-evil-map_n2_r0.4_v0.1-2.png");
  const std::string md = reportMarkdown(summarizeBatch(std::vector<RunRecord>{}), {"t", 0, 0}, l);
  EXPECT_NE(md.find("\n## Plots\n"), std::string::npos);
  EXPECT_NE(md.find("### two-rooms, 1 robot, r = 0.4 m, v = 0.1 m/iteration\n\n"
                    "![coverage: two-rooms, 1 robot, r = 0.4 m, v = 0.1 m/iteration]"
                    "(plots/coverage_two-rooms_n1_r0.4_v0.1.png)\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1.5 IQR"), std::string::npos);
  EXPECT_EQ(reportMarkdown(summarizeBatch(std::vector<RunRecord>{}), {"t", 0, 0}).find("Plots"),
            std::string::npos);
}

TEST(BatchReport, ReportFilesGoBelowTheDirectory) {
  test::ScratchDir dir;
  const std::vector<std::uint8_t> bytes = {1, 2, 3};
  writeReportFile(dir.path(), "plots/a.png", bytes);
  EXPECT_EQ(readFileBytes(dir / "plots/a.png"), bytes);
}

TEST(BatchReport, MarkdownAndCsvShowTheStatistics) {
  RunRecord a = sampleRecord(), b = sampleRecord();
  a.strategy = b.strategy = "mindist";
  a.strategy_name = b.strategy_name = "mindist";
  b.start = 4;
  b.index = 18;
  a.iterations_to = {5, 10, 12, 14, 16};
  b.iterations_to = {5, 20, 22, 24, -1};
  const std::vector<RunRecord> records = {a, b};
  const BatchSummary s = summarizeBatch(records);
  const std::string md = reportMarkdown(s, {"test", 4, 2});
  EXPECT_NE(md.find("2 runs recorded of 4 in the sweep (**2 missing**"), std::string::npos);
  EXPECT_NE(
      md.find("| office | mindist | 2 | 2 | 0.1 | 2 | 0 | 15.0 +- 7.1 | 15.0 | [-48.5, 78.5] |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| office | mindist | 2 | 2 | 0.1 | 1 | 1 | 16.0 +- - | 16.0 | [-, -] |"),
            std::string::npos);
  EXPECT_EQ(md.find("comm"), std::string::npos);  // no communication column for ideal runs
  const std::string csv = reportCsv(s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "section,map,strategy,baseline,team_size,range_m,speed_m_per_it,metric,runs,complete,n,"
            "excluded,mean,"
            "std,median,ci_low,ci_high,wins,ties,losses,comm_model,comm_range_m,comm_loss,"
            "comm_latency_it");
  EXPECT_NE(csv.find("\nsummary,office,mindist,,2,2,0.1,it90,2,0,2,0,15,7.0710678118654755,15,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nsummary,office,mindist,,2,2,0.1,it100,2,0,1,1,16,,16,,,,,,ideal,inf,0,0\n"),
            std::string::npos)
      << csv;
}

TEST(BatchReport, LimitedRunsGetACommunicationColumnAndGroupsByIt) {
  std::vector<RunRecord> records;
  for (const double c : {5.0, 2.0})
    for (const int start : {0, 1}) {
      RunRecord r = sampleRecord();
      r.strategy = r.strategy_name = "mindist";
      r.comm_model = CommModel::Limited;
      r.comm_range = c;
      r.start = start;
      r.index = records.size();
      r.iterations_to = {5, c > 3 ? 10 : 30, 12, 14, 16};
      records.push_back(r);
    }
  const BatchSummary s = summarizeBatch(records);
  ASSERT_EQ(s.groups.size(), 2u);
  const std::string md = reportMarkdown(s, {"test", 4, 4});
  EXPECT_NE(md.find("| map | strategy | robots | r | v | comm | runs | complete |\n|---|---|---|---|---|---|---|---|"),
            std::string::npos)
      << md;
  for (const char* row : {"| office | mindist | 2 | 2 | 0.1 | c = 5 m, loss 0, latency 0 | 2 | 0 | 10.0 +- 0.0 |",
                          "| office | mindist | 2 | 2 | 0.1 | c = 2 m, loss 0, latency 0 | 2 | 0 | 30.0 +- 0.0 |"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  EXPECT_NE(reportCsv(s).find(",limited,2,0,0\n"), std::string::npos);
  const std::vector<ReportPlotLinks> links = reportPlotLinks(plotGroups(records));
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].coverage, "plots/coverage_office_n2_r2_v0.1_c5_l0_d0.png");
  EXPECT_NE(links[1].heading.find("c = 2 m, loss 0, latency 0"), std::string::npos);
}

}  // namespace
}  // namespace dc::io
