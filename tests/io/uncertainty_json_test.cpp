// The uncertainty block: both forms, which interval of a fit result is used,
// and the errors that name the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <yieldtrack/io/uncertainty_json.h>

namespace yieldtrack {
namespace {

std::filesystem::path write_fit_result(const std::string& text) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("yieldtrack_uncertainty_" +
                       std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "fit_result.json") << text;
  return folder;
}

TEST(UncertaintyJson, ReadsIntervalsAsWritten) {
  const Uncertainty u = io::parse_uncertainty(
      io::Json::parse(R"({"constants": {"k0": [1.9, 2.1], "mu": [0.08, 0.12]}})"), ".",
      "plan.uncertainty");
  ASSERT_EQ(u.constants.size(), 2u);
  EXPECT_EQ(u.constants.at("k0").lo, 1.9);
  EXPECT_EQ(u.constants.at("mu").hi, 0.12);
  EXPECT_EQ(u.source, "constants");
  EXPECT_EQ(u.path, "plan.uncertainty");
  EXPECT_EQ(io::uncertainty_json(u)["constants"]["k0"], io::Json::parse("[1.9, 2.1]"));
}

// The profile interval where both ends exist, the 95 % interval otherwise;
// profile-only names left out.
TEST(UncertaintyJson, TakesTheBoxOfAFitResult) {
  const auto folder = write_fit_result(R"({
    "estimates": {
      "k0": {"value": 2.2, "interval_95": [2.1, 2.3], "profile_interval_95": [2.12, 2.33]},
      "m1": {"value": 0.3, "interval_95": [0.2, 0.45], "profile_interval_95": [0.2, null]},
      "c": {"value": 1.0, "interval_95": [0.99, 1.01], "profile_interval_95": null}},
    "profile_constants": {"c": 1.0}})");
  const Uncertainty u = io::parse_uncertainty(io::Json::parse(R"({"fit": "fit_result.json"})"),
                                              folder, "uncertainty");
  std::filesystem::remove_all(folder);
  ASSERT_EQ(u.constants.size(), 2u);
  EXPECT_EQ(u.constants.at("k0").lo, 2.12);
  EXPECT_EQ(u.intervals.at("k0"), "profile_interval_95");
  EXPECT_EQ(u.constants.at("m1").hi, 0.45);
  EXPECT_EQ(u.intervals.at("m1"), "interval_95");
  EXPECT_EQ(u.level, 0.95);
}

TEST(UncertaintyJson, ErrorsNameTheField) {
  auto field_of = [](const char* text) {
    try {
      io::parse_uncertainty(io::Json::parse(text), ".", "uncertainty");
    } catch (const InputError& e) {
      return e.field() + ": " + e.rule();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of(R"({"fit": "f.json", "level": 0.9})").rfind("uncertainty.level: ", 0), 0u);
  EXPECT_NE(field_of(R"({"fit": "f.json", "level": 0.9})").find("95 %"), std::string::npos);
  EXPECT_EQ(field_of(R"({"constants": {"k0": [1]}})").rfind("uncertainty.constants.k0: ", 0), 0u);
  EXPECT_EQ(field_of(R"({})").rfind("uncertainty: ", 0), 0u);
  EXPECT_EQ(
      field_of(R"({"constants": {"k0": [1, 2]}, "level": 0.95})").rfind("uncertainty.level: ", 0),
      0u);
}

}  // namespace
}  // namespace yieldtrack
