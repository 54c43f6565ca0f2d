#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/io/csv_table.hpp"

using flapsim::CsvTable;
using flapsim::InputError;

static std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsCommentsQuotesAndLineNumbers) {
  const auto t = CsvTable::parse("# comment\nid,x,note\n1,0.5,\"a, b\"\n\n2,-1e-3,plain\n", "n.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.integer(0, "id"), 1);
  EXPECT_DOUBLE_EQ(t.number(1, "x"), -1e-3);
  EXPECT_EQ(t.text(0, "note"), "a, b");
  EXPECT_EQ(t.line(1), 5);
}

TEST(CsvTable, ErrorsNameFileLineAndColumn) {
  const auto t = CsvTable::parse("id,x\n1,abc\n", "nodes.csv");
  EXPECT_EQ(message_of([&] { t.number(0, "x"); }), "nodes.csv:2: column 'x': expected a number, got 'abc'");
  EXPECT_EQ(message_of([&] { t.number(0, "y"); }), "nodes.csv:1: missing column 'y'");
  EXPECT_EQ(message_of([&] { CsvTable::parse("id,x\n1\n", "e.csv"); }),
            "e.csv:2: expected 2 fields as in the header, got 1");
  EXPECT_EQ(message_of([&] { CsvTable::parse("id,x\n1,nan\n", "f.csv").number(0, "x"); }),
            "f.csv:2: column 'x': expected a number, got 'nan'");
}

// docs/case-format.md, Limits: integers are checked against their range as written, rows are counted as read.
TEST(CsvTable, IntegersAndRowsHaveBounds) {
  const auto t = CsvTable::parse("id\n2147483648\n-5\n", "n.csv");
  EXPECT_EQ(message_of([&] { t.integer(0, "id"); }),
            "n.csv:2: column 'id': expected an integer in [-2147483648, 2147483647], got '2147483648'");
  EXPECT_EQ(message_of([&] { t.integer(1, "id", 0, 10); }), "n.csv:3: column 'id': expected an integer in [0, 10], got '-5'");
  std::string rows = "x\n";
  for (std::size_t k = 0; k <= CsvTable::kMaxRows; ++k) rows += "1\n";
  EXPECT_EQ(message_of([&] { CsvTable::parse(rows, "big.csv"); }),
            "big.csv:1000002: more than 1000000 data rows (the most a table may have)");
}
