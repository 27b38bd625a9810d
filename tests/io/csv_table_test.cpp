#include "discoverage/io/csv_table.hpp"

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace dc::io {
namespace {

using test::expectInputError;

TEST(CsvTable, ReadsHeaderRowsAndLineNumbers) {
  const CsvTable t = parseCsvTable("a, b ,c\r\n1,2,3\n\n4,5,6\n", "t.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"4", "5", "6"}));
  EXPECT_EQ(t.lines, (std::vector<int>{2, 4}));  // the empty line 3 is skipped
  EXPECT_EQ(t.find("b"), 1u);
  EXPECT_EQ(t.find(" c "), 2u);
  EXPECT_FALSE(t.find("d").has_value());
}

TEST(CsvTable, UnquotesFieldsAndIgnoresAByteOrderMark) {
  const CsvTable t =
      parseCsvTable("\xEF\xBB\xBFname,\"x,y\"\n\"a, \"\"quoted\"\" b\",1\n", "t.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"name", "x,y"}));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][0], "a, \"quoted\" b");
  EXPECT_EQ(t.rows[0][1], "1");
}

TEST(CsvTable, AHeaderWithoutRowsIsAnEmptyTable) {
  const CsvTable t = parseCsvTable("x,y", "t.csv");
  EXPECT_EQ(t.columns.size(), 2u);
  EXPECT_TRUE(t.rows.empty());
}

TEST(CsvTable, ErrorsNameTheFileAndLine) {
  expectInputError([] { parseCsvTable("", "t.csv"); }, {"t.csv: empty file", "header"});
  expectInputError([] { parseCsvTable("\nx,y\n", "t.csv"); }, {"t.csv:1:", "header"});
  expectInputError([] { parseCsvTable("1,2\n3,4\n", "t.csv"); },
                   {"t.csv:1:", "only numbers", "header"});
  expectInputError([] { parseCsvTable("x,,y\n", "t.csv"); },
                   {"t.csv:1:", "header field 2 is empty"});
  expectInputError([] { parseCsvTable("x,y,x\n", "t.csv"); }, {"t.csv:1:", "'x' appears twice"});
  expectInputError([] { parseCsvTable("x,y\n1,2\n3\n", "t.csv"); },
                   {"t.csv:3:", "expected 2 fields", "got 1"});
  expectInputError([] { parseCsvTable("x,y\n1,2\n\"3,4\n", "t.csv"); },
                   {"t.csv:3:", "unterminated"});
}

TEST(CsvTable, ReadsAFileAndNamesAMissingOne) {
  test::ScratchDir dir;
  test::writeFile(dir / "t.csv", "x,y\n1,2\n");
  const CsvTable t = readCsvTable(dir / "t.csv");
  EXPECT_EQ(t.name, (dir / "t.csv").string());
  EXPECT_EQ(t.rows.size(), 1u);
  expectInputError([&] { readCsvTable(dir / "nope.csv"); }, {"nope.csv"});
}

TEST(CsvTable, TrimField) {
  EXPECT_EQ(trimField(" \ta b\t "), "a b");
  EXPECT_EQ(trimField("  "), "");
  EXPECT_EQ(trimField(""), "");
}

}  // namespace
}  // namespace dc::io
