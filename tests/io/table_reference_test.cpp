// A table reference in a scenario: the CSV is found relative to the scenario's
// folder, read by column name, fitted, and every bad file is an InputError
// naming the file, the row and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/io/table_reference.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

class TableReferenceJson : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("yt_table_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "data");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / "data" / name) << text;
  }
  ReferencePtr parse(const std::string& spec) {
    return parse_reference(parse_json_text(spec, "spec"), dir_, "reference");
  }
  // The InputError message of parsing `spec`.
  std::string error(const std::string& spec) {
    try {
      parse(spec);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
};

// ln y = 0.1 t^2 (1 - t/6): a cubic on [0, 4] with v'(4) = 0, 17 samples.
// `reordered`: columns y, batch, t.
std::string cubic_table(bool reordered = false) {
  std::string text = reordered ? "y,batch,t\n" : "t,y\n";
  for (int i = 0; i <= 16; ++i) {
    const double t = 0.25 * i, y = std::exp(0.1 * t * t * (1 - t / 6));
    char line[80];
    if (reordered) {
      std::snprintf(line, sizeof line, "%.17g,7,%.17g\n", y, t);
    } else {
      std::snprintf(line, sizeof line, "%.17g,%.17g\n", t, y);
    }
    text += line;
  }
  return text;
}

TEST_F(TableReferenceJson, RelativePathIsResolvedAgainstTheScenarioFolderAndTheFitIsExact) {
  write("schedule.csv", cubic_table());
  const ReferencePtr ref = parse(R"({"type": "table", "path": "data/schedule.csv"})");
  const auto* table = dynamic_cast<const TableReference*>(ref.get());
  ASSERT_NE(table, nullptr);
  // ln y is itself a cubic with v'(T) = 0: the spline space holds it exactly
  EXPECT_LT(table->fit().max_abs_log_residual, 1e-12);
  EXPECT_EQ(table->fit().points, 17);
  EXPECT_EQ(table->fit().source, "schedule.csv");
  const double t = 1.3;
  EXPECT_NEAR(ref->log_derivative(t), 0.2 * t - 0.05 * t * t, 1e-10);
}

TEST_F(TableReferenceJson, ColumnsAreFoundByNameAndKnotsAndSmoothingAreRead) {
  write("schedule.csv", cubic_table(true));
  const ReferencePtr ref =
      parse(R"({"type": "table", "path": "data/schedule.csv", "knots": 2, "smoothing": 0})");
  const auto& fit = dynamic_cast<const TableReference&>(*ref).fit();
  EXPECT_EQ(fit.intervals, 2);
  EXPECT_LT(fit.max_abs_log_residual, 1e-12);
  EXPECT_NE(error(R"({"type": "table", "path": "data/schedule.csv", "smooth": 1})")
                .find("reference.smooth"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "table", "path": "data/schedule.csv", "knots": 0})")
                .find("reference.knots = 0"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "table", "path": "data/schedule.csv", "smoothing": -2})")
                .find("reference.smoothing = -2"),
            std::string::npos);
}

TEST_F(TableReferenceJson, BadFilesNameTheFileRowAndColumn) {
  const std::string spec = R"({"type": "table", "path": "data/bad.csv"})";
  auto expect = [&](const std::string& text, const std::string& where, const std::string& rule) {
    write("bad.csv", text);
    const std::string message = error(spec);
    EXPECT_NE(message.find("reference.path: "), std::string::npos) << message;
    EXPECT_NE(message.find("bad.csv" + where), std::string::npos) << message;
    EXPECT_NE(message.find(rule), std::string::npos) << message;
  };
  expect("t,y\n0,1\n1,2\n2,abc\n3,1\n", ", row 4, column y = \"abc\"", "must be a number");
  expect("t,y\n0,1\n1,2\n1,3\n3,1\n4,1\n", ", row 4, column t = 1", "increase strictly");
  expect("t,y\n0,1\n1,2\n2,0\n3,1\n4,1\n", ", row 4, column y = 0", "must be > 0");
  expect("t,y\n0,1\n1,2\n2,3\n", ", row 5, column t", "needs at least 4 samples");
  expect("time,y\n0,1\n", ", row 1", "must name the columns t and y");
  expect("t,y\n0,1\n1\n", ", row 3, column y", "no cell");
  expect("", ", row 1", "empty");
  const std::string missing = error(R"({"type": "table", "path": "data/none.csv"})");
  EXPECT_NE(missing.find("reference.path"), std::string::npos) << missing;
  EXPECT_NE(missing.find("none.csv"), std::string::npos) << missing;
  EXPECT_NE(missing.find("not found"), std::string::npos) << missing;
}

}  // namespace
}  // namespace yieldtrack::io
