#include "discoverage/io/comparison_table.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dc::io {
namespace {

std::vector<ComparisonRow> rows() {
  ComparisonRow a{"discoverage", "complete", 1428, 895, 1048, 1413, 142.799999999996, 1.2345};
  ComparisonRow b{"mindist", "max_iterations", 300, 250, -1, -1, 30.0, 0.5};
  return {a, b};
}

TEST(ComparisonTable, CsvHasTheColumnsAndEmptyFieldsForMilestonesNeverReached) {
  EXPECT_EQ(comparisonCsv(rows()),
            "strategy,status,iterations,iterations_to_90,iterations_to_99,iterations_to_100,path_"
            "length_m,"
            "wall_time_s\n"
            "discoverage,complete,1428,895,1048,1413,142.80,1.234\n"
            "mindist,max_iterations,300,250,,,30.00,0.500\n");
}

TEST(ComparisonTable, MarkdownIsATableWithOneLinePerRun) {
  const std::string md = comparisonMarkdown(rows());
  EXPECT_EQ(md.substr(0, md.find('\n')),
            "| strategy | status | iterations | to 90 % | to 99 % | to 100 % | path length [m] | "
            "wall time [s] |");
  EXPECT_NE(md.find("| discoverage | complete | 1428 | 895 | 1048 | 1413 | 142.80 | 1.234 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| mindist | max_iterations | 300 | 250 | - | - | 30.00 | 0.500 |\n"),
            std::string::npos);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4);
}

}  // namespace
}  // namespace dc::io
