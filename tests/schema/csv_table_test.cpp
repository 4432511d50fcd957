/// @file Tests of the CSV table reader (schema/csv_table.h): the accepted format, and every error
/// with its line and column (docs/style.md §6, "Bad input").

#include "schema/csv_table.h"

#include <gtest/gtest.h>

namespace ferro::schema {
namespace {

std::vector<std::string> Errors(const Diagnostics& d) {
  std::vector<std::string> out;
  for (const Diagnostic& item : d.items()) out.push_back(item.Format());
  return out;
}

TEST(CsvTable, ReadsHeaderRowsAndLines) {
  Diagnostics d;
  CsvTable t;
  const bool ok = ParseCsvTable("\xEF\xBB\xBF# comment\n a , b\r\n\n1, 2.5e3\r\n  # another\n-3,+4\n", "t.csv",
                                {"a", "b"}, "key", &d, &t);
  ASSERT_TRUE(ok) << d.Format();
  EXPECT_EQ(t.file, "t.csv");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{1.0, 2500.0}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{-3.0, 4.0}));
  EXPECT_EQ(t.row_lines, (std::vector<int>{4, 6}));
}

TEST(CsvTable, AnyHeaderWhenNoneIsExpected) {
  Diagnostics d;
  CsvTable t;
  ASSERT_TRUE(ParseCsvTable("x,y,z\n1,2,3", "t.csv", {}, "key", &d, &t)) << d.Format();
  EXPECT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.rows.size(), 1u);
}

TEST(CsvTable, EmptyFile) {
  Diagnostics d;
  CsvTable t;
  EXPECT_FALSE(ParseCsvTable("# only a comment\n", "t.csv", {"a", "b"}, "geometry.rails.left", &d, &t));
  ASSERT_EQ(Errors(d).size(), 1u);
  EXPECT_EQ(Errors(d)[0],
            "t.csv: error: geometry.rails.left: the file has no header line; expected a "
            "header 'a,b' and data rows, got an empty file");
}

TEST(CsvTable, WrongHeader) {
  Diagnostics d;
  CsvTable t;
  EXPECT_FALSE(ParseCsvTable("\na,c\n1,2\n", "t.csv", {"a", "b"}, "k", &d, &t));
  ASSERT_EQ(Errors(d).size(), 1u);
  EXPECT_EQ(Errors(d)[0], "t.csv:2:1: error: k: unexpected CSV header; expected 'a,b', got 'a,c'");
}

TEST(CsvTable, RaggedAndNonNumericLinesAreAllReported) {
  Diagnostics d;
  CsvTable t;
  EXPECT_FALSE(ParseCsvTable("a,b\n1,2,3\n1\n1,abc\n,2\n1,nan\n5,6\n", "t.csv", {"a", "b"}, "k", &d, &t));
  const std::vector<std::string> e = Errors(d);
  ASSERT_EQ(e.size(), 5u) << d.Format();
  EXPECT_EQ(e[0], "t.csv:2:1: error: k: wrong number of columns; expected 2 (as in the header 'a,b'), got 3");
  EXPECT_EQ(e[1], "t.csv:3:1: error: k: wrong number of columns; expected 2 (as in the header 'a,b'), got 1");
  EXPECT_EQ(e[2], "t.csv:4:3: error: k: column 'b': expected a finite number, got 'abc'");
  EXPECT_EQ(e[3], "t.csv:5:1: error: k: column 'a': expected a finite number, got ''");
  EXPECT_EQ(e[4], "t.csv:6:3: error: k: column 'b': expected a finite number, got 'nan'");
  EXPECT_EQ(t.rows.size(), 1u);  // the good line is still read
}

TEST(CsvTable, ReportsAtMostTheLimitPerFile) {
  std::string text = "a\n";
  for (int i = 0; i < kMaxCsvErrorsPerFile + 10; ++i) text += "x\n";
  Diagnostics d;
  CsvTable t;
  EXPECT_FALSE(ParseCsvTable(text, "t.csv", {"a"}, "k", &d, &t));
  ASSERT_EQ(d.error_count(), kMaxCsvErrorsPerFile + 1);
  EXPECT_EQ(d.items().back().Format(),
            "t.csv:22:1: error: k: further problems in this file are not reported (more than 20); "
            "fix the ones above first");
}

TEST(CsvTable, UnreadableFileIsReportedWhereItWasNamed) {
  Diagnostics d;
  CsvTable t;
  EXPECT_FALSE(ReadCsvTable("/nonexistent/x.csv", {"a"}, "geometry.rails.right", {"model.yaml", 7, 12}, &d, &t));
  ASSERT_EQ(Errors(d).size(), 1u);
  EXPECT_EQ(Errors(d)[0],
            "model.yaml:7:12: error: geometry.rails.right: cannot read the CSV file (no such file); "
            "expected a readable CSV file, got '/nonexistent/x.csv'; hint: relative paths are "
            "resolved against the model file's folder");
}

TEST(CsvTable, ReadsAShippedFile) {
  Diagnostics d;
  CsvTable t;
  ASSERT_TRUE(ReadCsvTable(std::string(FERRO_TEST_DATA_DIR) + "/io/straight_12m_left.csv", {}, "k", {}, &d, &t))
      << d.Format();
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[2][0], 12.0);
  EXPECT_EQ(t.row_lines[2], 4);
}

}  // namespace
}  // namespace ferro::schema
