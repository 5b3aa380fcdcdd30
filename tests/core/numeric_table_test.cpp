#include "marops/core/numeric_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "marops/core/error.hpp"

namespace {

using marops::NumericTable;
using marops::NumericTableRules;
using marops::read_numeric_table;

NumericTable read(const std::string& text, const NumericTableRules& rules = {}) {
  std::istringstream in(text);
  return read_numeric_table(in, "t.csv", rules);
}

// The message of the error reading `text` throws (empty when it does not throw).
std::string error_of(const std::string& text, const NumericTableRules& rules = {}) {
  try {
    read(text, rules);
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::config);
    return e.what();
  }
  return {};
}

TEST(NumericTable, CommentsHeaderAndSeparators) {
  const auto t = read("# a comment\n\n   \n  # indented comment\nomega density\n0.5,1\n1.0;2.5\n1.5 \t 3e-1\n, 2.0 ,4 ,\n");
  ASSERT_EQ(t.names.size(), 2u);
  EXPECT_EQ(t.names[0], "omega");
  EXPECT_EQ(t.width, 2u);
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.at(0, 0), 0.5);
  EXPECT_EQ(t.at(1, 1), 2.5);
  EXPECT_EQ(t.at(2, 1), 0.3);
  EXPECT_EQ(t.at(3, 0), 2.0);
  EXPECT_EQ(t.lines[0], 6);
  EXPECT_EQ(t.lines[3], 9);
  EXPECT_EQ(t.column(1), (std::vector<double>{1.0, 2.5, 0.3, 4.0}));
}

TEST(NumericTable, CrlfLinesReadAsLf) {
  const auto lf = read("# c\nx,y\n1,2\n3,4\n");
  const auto crlf = read("# c\r\nx,y\r\n1,2\r\n3,4\r\n");
  EXPECT_EQ(crlf.names, lf.names);
  EXPECT_EQ(crlf.names[1], "y");  // no '\r' left in the last name
  EXPECT_EQ(crlf.values, lf.values);
  // A CRLF blank line is blank.
  EXPECT_EQ(read("1,2\r\n\r\n3,4\r\n").rows(), 2u);
}

TEST(NumericTable, NumbersParseAsStrtodDoes) {
  // The values are the doubles strtod gives (correctly rounded decimal), so tables written with to_chars read back exactly.
  NumericTableRules rules;
  rules.header = NumericTableRules::Header::none;
  const auto t = read("0.1 -2.5e-3 7 +4 1e300\n", rules);
  EXPECT_EQ(t.values, (std::vector<double>{0.1, -2.5e-3, 7.0, 4.0, 1e300}));
}

TEST(NumericTable, GarbageIsRefusedWithFileLineAndColumn) {
  EXPECT_EQ(error_of("x,y\n1,2\n3,abc\n"), "t.csv:3:3: 'abc' is not a number");
  EXPECT_EQ(error_of("1,2\n1.5x,2\n"), "t.csv:2:1: '1.5x' is not a number");
  // Columns count characters of the line, separators included.
  EXPECT_EQ(error_of("1,2\n1,  2,  x\n"), "t.csv:2:9: 'x' is not a number");
  // A first line with a number among its fields is data, not a header: its garbage is an error.
  EXPECT_EQ(error_of("0.1,abc\n1,2\n"), "t.csv:1:5: 'abc' is not a number");
  // The error names what the table is when the rules say.
  NumericTableRules rules;
  rules.what = "spectrum table";
  EXPECT_EQ(error_of("1,2\n1,z\n", rules), "spectrum table: t.csv:2:3: 'z' is not a number");
  // Garbage after CRLF still names the right column.
  EXPECT_EQ(error_of("1,2\r\n1,#\r\n"), "t.csv:2:3: '#' is not a number");
}

TEST(NumericTable, NonFiniteValuesOnlyWhenAllowed) {
  EXPECT_EQ(error_of("1,nan\n"), "t.csv:1:3: 'nan' is not finite");
  EXPECT_EQ(error_of("1,-inf\n"), "t.csv:1:3: '-inf' is not finite");
  NumericTableRules rules;
  rules.allow_non_finite = true;
  const auto t = read("1,nan\n2,inf\n", rules);
  EXPECT_TRUE(std::isnan(t.at(0, 1)));
  EXPECT_TRUE(std::isinf(t.at(1, 1)));
}

TEST(NumericTable, RowWidths) {
  EXPECT_EQ(error_of("1,2\n3,4,5\n"), "t.csv:2: expected 2 fields (as the rows before), found 3");
  NumericTableRules fourteen;
  fourteen.columns = 3;
  EXPECT_EQ(error_of("h\n1,2\n", fourteen), "t.csv:2: expected 3 fields, found 2");
  NumericTableRules two;
  two.min_columns = 2;
  EXPECT_EQ(error_of("1\n", two), "t.csv:1: expected at least 2 fields, found 1");
}

TEST(NumericTable, RequiredHeaderNamesTheColumns) {
  NumericTableRules rules;
  rules.header = NumericTableRules::Header::required;
  const auto t = read("time,a.b,c[1]\n0,1,2\n", rules);
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "a.b", "c[1]"}));
  EXPECT_EQ(error_of("time,a\n0,1,2\n", rules), "t.csv:2: expected 2 fields (as the header names), found 3");
  EXPECT_EQ(error_of("# only a comment\n", rules), "t.csv: no header line");
  // A header of numbers is still a header when one is required.
  EXPECT_EQ(read("1,2\n3,4\n", rules).rows(), 1u);
}

TEST(NumericTable, TooFewRows) {
  NumericTableRules rules;
  rules.min_rows = 2;
  EXPECT_EQ(error_of("x,y\n1,2\n", rules), "t.csv: needs at least 2 data rows, found 1");
  EXPECT_EQ(error_of("x,y\n"), "t.csv: needs at least 1 data row, found 0");
}

TEST(NumericTable, FilesAndMissingFiles) {
  const std::string path = ::testing::TempDir() + "marops_numeric_table.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "a;b\r\n1;2\r\n";
  }
  const auto t = read_numeric_table(path, {});
  EXPECT_EQ(t.values, (std::vector<double>{1.0, 2.0}));
  std::remove(path.c_str());
  try {
    read_numeric_table(path, {});
    FAIL() << "a missing file must throw";
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::io);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
