// Reactor logs from CSV: columns by name in any order, empty y, blank lines;
// a missing column, a cell that is not a number, a non-finite value and a
// missing cell are InputErrors naming the file, the row and the column. The
// writer's text reads back to the same numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/model/input_error.h"
#include <yieldtrack/io/reactor_log_csv.h>

namespace yieldtrack::io {
namespace {

TEST(ReactorLogCsv, ReadsColumnsByNameWithEmptyYields) {
  const ReactorLog log = parse_reactor_log_csv(
      "y,batch,D,t\n,7,0.8,0\n1.5,7,0.8,0.5\n\n1.75,7,1.2,1\n", "run.csv", "data");
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.t, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(log.dilution, (std::vector<double>{0.8, 0.8, 1.2}));
  EXPECT_TRUE(std::isnan(log.y[0]));
  EXPECT_EQ(log.y[2], 1.75);
  EXPECT_EQ(log.rows, (std::vector<int>{2, 3, 5}));  // the blank line is row 4
}

TEST(ReactorLogCsv, ErrorsNameFileRowAndColumn) {
  auto field_of = [](const std::string& text) {
    return testing::input_error([&] { parse_reactor_log_csv(text, "run.csv", "data"); }).field();
  };
  EXPECT_EQ(field_of("t,y\n0,1\n"), "data: run.csv, row 1, column D");
  EXPECT_EQ(field_of("t,D,y\n0,0.8,1\n0.5,x,1\n"), "data: run.csv, row 3, column D");
  EXPECT_EQ(field_of("t,D,y\n0,0.8,nan\n"), "data: run.csv, row 2, column y");
  EXPECT_EQ(field_of("t,D,y\n0,inf,1\n"), "data: run.csv, row 2, column D");
  EXPECT_EQ(field_of("t,D,y\n0,0.8\n"), "data: run.csv, row 2, column y");
  EXPECT_EQ(field_of("t,D,y,t\n0,0.8,1,0\n"), "data: run.csv, row 1, column t");
  EXPECT_EQ(field_of(""), "data: run.csv, row 1");
}

TEST(ReactorLogCsv, WrittenTextReadsBack) {
  ReactorLog log;
  log.t = {0, 0.1, 1.0 / 3};
  log.dilution = {0.8, 1.0 / 7, 1.2};
  log.y = {NAN, 2.5, 1e-7};
  const std::string text = reactor_log_csv(log, {{"measure", {0, 1, 1}}});
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,D,y,measure");
  const ReactorLog back = parse_reactor_log_csv(text, "plan.csv", "data");
  EXPECT_EQ(back.t, log.t);
  EXPECT_EQ(back.dilution, log.dilution);
  EXPECT_TRUE(std::isnan(back.y[0]));
  EXPECT_EQ(back.y[2], 1e-7);
}

}  // namespace
}  // namespace yieldtrack::io
