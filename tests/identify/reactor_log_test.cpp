// The reactor log: int D of a zero-order hold against the sum written out by
// hand, and every broken rule an InputError naming the entry (file, row and
// column for a file, data.<column>[i] inline).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/model/input_error.h"
#include <yieldtrack/identify/reactor_log.h>

namespace yieldtrack {
namespace {

ReactorLog sample_log() {
  ReactorLog log;
  log.source = "run1.csv";
  log.t = {1, 1.5, 3, 4};
  log.dilution = {0.8, 1.2, 1.0, 0.9};
  log.y = {NAN, 2.0, 2.5, 3.0};
  log.rows = {2, 3, 5, 6};
  return log;
}

TEST(ReactorLog, IntegratesTheHeldDilution) {
  const std::vector<double> theta = cumulative_dilution(sample_log());
  EXPECT_DOUBLE_EQ(theta[0], 0);
  EXPECT_DOUBLE_EQ(theta[1], 0.8 * 0.5);
  EXPECT_DOUBLE_EQ(theta[2], 0.8 * 0.5 + 1.2 * 1.5);
  EXPECT_DOUBLE_EQ(theta[3], 0.8 * 0.5 + 1.2 * 1.5 + 1.0 * 1.0);
  EXPECT_EQ(sample_log().measured(), (std::vector<std::size_t>{1, 2, 3}));
}

TEST(ReactorLog, NamesFileRowAndColumnOfEachBrokenRule) {
  ReactorLog log = sample_log();
  log.t[2] = 1.2;  // time going back
  InputError e = testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); });
  EXPECT_EQ(e.field(), "data: run1.csv, row 5, column t");
  EXPECT_EQ(e.value(), "1.2");
  log = sample_log();
  log.y[3] = -0.3;
  e = testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); });
  EXPECT_EQ(e.field(), "data: run1.csv, row 6, column y");
  log = sample_log();
  log.y[1] = INFINITY;
  EXPECT_EQ(testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); }).field(),
            "data: run1.csv, row 3, column y");
  log = sample_log();
  log.dilution[1] = 1.7;  // outside [0.5, 1.5]
  e = testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); });
  EXPECT_EQ(e.field(), "data: run1.csv, row 3, column D");
  EXPECT_NE(e.rule().find("dilution_bounds [0.5, 1.5]"), std::string::npos);
  log = sample_log();
  log.y = {NAN, NAN, NAN, NAN};
  EXPECT_NE(
      testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); }).rule().find("no measured"),
      std::string::npos);
}

TEST(ReactorLog, InlineDataIsNamedByIndex) {
  ReactorLog log = sample_log();
  log.rows.clear();
  log.source = log.path = "data[1]";
  log.y[2] = 0;
  EXPECT_EQ(testing::input_error([&] { check_reactor_log(log, 0.5, 1.5); }).field(),
            "data[1].y[2]");
}

}  // namespace
}  // namespace yieldtrack
