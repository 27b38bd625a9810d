#include "discoverage/io/table_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io_test_util.hpp"

namespace dc::io {
namespace {

using test::expectInputError;

// A tiny runs table: strategy, team size, range and two measures.
CsvTable runsTable() {
  return parseCsvTable(
      "strategy,team,range,it99,time\n"
      "mindist,4,2,300,0.5\n"
      "discoverage,2,2,500,1.0\n"
      "mindist,2,2,520,0.25\n"
      "discoverage,4,2,280,2.0\n"
      "discoverage,16,2.0,90,4.0\n"
      "mindist,16,3,80,\n"
      "discoverage,8,2,nan,3.0\n",
      "runs.csv");
}

TEST(TableSeries, OneSeriesWithoutSeriesColumnsSortedByX) {
  const CsvTable t = runsTable();
  const TableSeries s = tableSeries(t, {"team", "it99", {}, {}, false, false});
  ASSERT_EQ(s.series.size(), 1u);
  EXPECT_EQ(s.series[0].name, "");
  const std::vector<Vec2> want = {{2, 500}, {2, 520}, {4, 300}, {4, 280}, {16, 90}, {16, 80}};
  EXPECT_EQ(s.series[0].points, want);  // equal x keep their file order
  EXPECT_EQ(s.missing_rows, 1);         // the nan
  EXPECT_EQ(s.filtered_rows, 0);
}

TEST(TableSeries, GroupsByTheSeriesColumnsInNaturalOrder) {
  const CsvTable t = runsTable();
  const TableSeries s = tableSeries(t, {"team", "time", {"strategy"}, {}, false, false});
  ASSERT_EQ(s.series.size(), 2u);
  EXPECT_EQ(s.series[0].name, "strategy=discoverage");
  EXPECT_EQ(s.series[0].points, (std::vector<Vec2>{{2, 1.0}, {4, 2.0}, {8, 3.0}, {16, 4.0}}));
  EXPECT_EQ(s.series[1].name, "strategy=mindist");
  EXPECT_EQ(s.series[1].points, (std::vector<Vec2>{{2, 0.25}, {4, 0.5}}));
  EXPECT_EQ(s.missing_rows, 1);  // the empty time

  // Numbers by value (2 < 4 < 16, not "16" < "2"), tuples column by column.
  const TableSeries by_team =
      tableSeries(t, {"it99", "time", {"team", "strategy"}, {}, false, false});
  std::vector<std::string> names;
  for (const NamedPoints& p : by_team.series) names.push_back(p.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"team=2, strategy=discoverage", "team=2, strategy=mindist",
                                      "team=4, strategy=discoverage", "team=4, strategy=mindist",
                                      "team=16, strategy=discoverage"}));
}

TEST(TableSeries, NumbersBeforeText) {
  const CsvTable t = parseCsvTable("k,x,y\nb,1,1\n10,1,1\na,1,1\n9,1,1\n", "t.csv");
  const TableSeries s = tableSeries(t, {"x", "y", {"k"}, {}, false, false});
  ASSERT_EQ(s.series.size(), 4u);
  EXPECT_EQ(s.series[0].name, "k=9");
  EXPECT_EQ(s.series[1].name, "k=10");
  EXPECT_EQ(s.series[2].name, "k=a");
  EXPECT_EQ(s.series[3].name, "k=b");
}

TEST(TableSeries, WhereFiltersAllMustPassNumbersByValue) {
  const CsvTable t = runsTable();
  const TableSeries s = tableSeries(
      t, {"team", "it99", {}, {{"strategy", "discoverage"}, {"range", "2.0"}}, false, false});
  ASSERT_EQ(s.series.size(), 1u);
  EXPECT_EQ(s.series[0].points,
            (std::vector<Vec2>{{2, 500}, {4, 280}, {16, 90}}));  // "2" and "2.0" match
  EXPECT_EQ(s.filtered_rows, 3);
  EXPECT_EQ(s.missing_rows, 1);  // the discoverage row with it99 nan; filters come first
}

TEST(TableSeries, LogAxesTransformAndRejectNonPositiveValues) {
  const CsvTable t = parseCsvTable("x,y\n100,0.01\n1,1000\n", "t.csv");
  const TableSeries s = tableSeries(t, {"x", "y", {}, {}, true, true});
  ASSERT_EQ(s.series.size(), 1u);
  ASSERT_EQ(s.series[0].points.size(), 2u);
  EXPECT_DOUBLE_EQ(s.series[0].points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(s.series[0].points[0].y, 3.0);
  EXPECT_DOUBLE_EQ(s.series[0].points[1].x, 2.0);
  EXPECT_DOUBLE_EQ(s.series[0].points[1].y, -2.0);

  const CsvTable bad = parseCsvTable("x,y\n1,1\n2,0\n3,-1\n", "t.csv");
  expectInputError(
      [&] {
        tableSeries(bad, {"x", "y", {}, {}, false, true});
      },
      {"t.csv:3:", "y column 'y'", "log axis", "> 0"});
  EXPECT_NO_THROW(tableSeries(bad, {"x", "y", {}, {}, true, false}));
}

TEST(TableSeries, ErrorsNameTheFileLineAndColumn) {
  const CsvTable t = parseCsvTable("x,y,k\n1,2,a\n2,two,b\n", "t.csv");
  expectInputError(
      [&] {
        tableSeries(t, {"x", "y", {}, {}, false, false});
      },
      {"t.csv:3:", "y column 'y'", "expected a number", "'two'"});
  expectInputError(
      [&] {
        tableSeries(t, {"z", "y", {}, {}, false, false});
      },
      {"t.csv:1:", "x column 'z' is not in the header", "x, y, k"});
  expectInputError(
      [&] {
        tableSeries(t, {"x", "y", {"q"}, {}, false, false});
      },
      {"t.csv:1:", "series column 'q'"});
  expectInputError(
      [&] {
        tableSeries(t, {"x", "y", {}, {{"q", "1"}}, false, false});
      },
      {"t.csv:1:", "filter column 'q'"});
  expectInputError(
      [&] {
        tableSeries(t, {"x", "y", {}, {{"k", "c"}}, false, false});
      },
      {"t.csv: no rows to plot", "2 fail the filters"});
  const CsvTable inf = parseCsvTable("x,y\n1,inf\n", "t.csv");
  expectInputError(
      [&] {
        tableSeries(inf, {"x", "y", {}, {}, false, false});
      },
      {"t.csv:2:", "'inf'"});
  const CsvTable huge = parseCsvTable("x,y\n1,1e300\n2,-1e301\n", "t.csv");
  expectInputError(
      [&] {
        tableSeries(huge, {"x", "y", {}, {}, false, false});
      },
      {"t.csv:3:", "too large"});
  const CsvTable empty = parseCsvTable("x,y\n,1\n2,NaN\n", "t.csv");
  expectInputError(
      [&] {
        tableSeries(empty, {"x", "y", {}, {}, false, false});
      },
      {"no rows to plot", "2 have no x or y"});
}

TEST(TableSeries, TooManySeriesIsAnError) {
  std::string text = "k,x,y\n";
  for (std::size_t i = 0; i <= kMaxTableSeries; ++i) text += std::to_string(i) + ",1,1\n";
  const CsvTable t = parseCsvTable(text, "t.csv");
  expectInputError(
      [&] {
        tableSeries(t, {"x", "y", {"k"}, {}, false, false});
      },
      {"t.csv:1:", "more than 18 series"});
  EXPECT_NO_THROW(tableSeries(t, {"x", "y", {"k"}, {{"k", "0"}}, false, false}));
}

// Seeded random tables against a naive grouping: every kept row lands in exactly its series, in
// x order, and the counts add up.
TEST(TableSeries, MatchesANaiveGroupingOnRandomTables) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 20; ++round) {
    std::string text = "g,h,x,y\n";
    std::uniform_int_distribution<int> small(0, 2), value(0, 20), kind(0, 9);
    struct Row {
      std::string g, h;
      int x, y;
      bool missing;
    };
    std::vector<Row> rows;
    for (int r = 0; r < 40; ++r) {
      Row row{std::to_string(small(rng)), small(rng) == 0 ? "a" : "b", value(rng), value(rng),
              kind(rng) == 0};
      rows.push_back(row);
      text += row.g + "," + row.h + "," + std::to_string(row.x) + "," +
              (row.missing ? "" : std::to_string(row.y)) + "\n";
    }
    const TableSeries s = tableSeries(parseCsvTable(text, "r.csv"),
                                      {"x", "y", {"g", "h"}, {{"h", "b"}}, false, false});
    int kept = 0;
    for (const NamedPoints& p : s.series) {
      EXPECT_TRUE(std::is_sorted(p.points.begin(), p.points.end(),
                                 [](Vec2 a, Vec2 b) { return a.x < b.x; }));
      std::vector<Vec2> want;
      for (const Row& row : rows)
        if (!row.missing && row.h == "b" && p.name == "g=" + row.g + ", h=b")
          want.push_back({double(row.x), double(row.y)});
      std::stable_sort(want.begin(), want.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
      EXPECT_EQ(p.points, want) << p.name;
      kept += static_cast<int>(p.points.size());
    }
    EXPECT_EQ(kept + s.filtered_rows + s.missing_rows, 40);
  }
}

}  // namespace
}  // namespace dc::io
