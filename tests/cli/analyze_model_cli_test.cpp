// yieldtrack analyze-model as a user runs it: exit codes, messages, the report.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace analyze_model_cli_test {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

fs::path scratch(const std::string& name) {
  static const fs::path dir = [] {
    fs::path d =
        fs::temp_directory_path() / ("yieldtrack_analyze_model_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir / name;
}

Result run(const std::string& arguments) {
  const fs::path out = scratch("stdout.txt"), err = scratch("stderr.txt");
  const std::string command = std::string(YIELDTRACK_CLI) + " analyze-model " + arguments + " >" +
                              out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

fs::path write_model(const std::string& name, const std::string& text) {
  const fs::path path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

const std::string kPaper = std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/model.json";

std::string paper_with(const std::string& key, const std::string& value) {
  nlohmann::json json = nlohmann::json::parse(slurp(kPaper));
  json[key] = nlohmann::json::parse(value);
  return json.dump();
}

TEST(AnalyzeModelCli, PaperReportHasTheDocumentedKeys) {
  const fs::path report = scratch("report.json");
  const Result r =
      run(kPaper + " --initial-profile \"exp(-a)\" --make-compatible --output " + report.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("D* = 1"), std::string::npos) << r.out;
  const auto json = nlohmann::json::parse(slurp(report));
  EXPECT_NEAR(json["equilibrium_dilution"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(json["calibrated_constants"]["k0"].get<double>(), 2.00038, 2e-5);
  EXPECT_EQ(json["spectrum_count"].get<int>(), static_cast<int>(json["spectrum"].size()));
  EXPECT_NEAR(json["spectrum"][1][0].get<double>(), -2.0169, 1e-4);
  EXPECT_NEAR(json["spectrum"][1][1].get<double>(), 4.4134, 1e-4);
  for (const char* key : {"A1", "A2", "B1", "B3", "A3"})
    EXPECT_TRUE(json["assumptions"][key]["ok"].get<bool>()) << key;
  EXPECT_NEAR(json["assumptions"]["B3"]["sigma_max"].get<double>(), 0.7727, 1e-4);
  EXPECT_GT(json["projection"].get<double>(), 0.0);
}

TEST(AnalyzeModelCli, PaperPrintedProfileIsRejected) {
  const Result r = run(kPaper + " --initial-profile \"-0.054*a + exp(-1.30*a)\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("A3 fails"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<k, x0> = 0.713"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("x0(0) = 1"), std::string::npos) << r.err;
}

TEST(AnalyzeModelCli, BadInputExitsWithTwoAndAClearMessage) {
  struct Case {
    std::string name, text, expected;
  };
  const Case cases[] = {
      {"malformed.json", "{\"age_max\": 2,\n \"mortality\" 0.1}", "line 2"},
      {"unknown.json", paper_with("birth_kernal", "\"a\""), "birth_kernal"},
      {"syntax.json", paper_with("birth_kernel", "\"k0*a*(2-a\""), "col 10: expected ')'"},
      {"undefined.json", paper_with("birth_kernel", "\"k1*a\""), "'k1'"},
      {"negative.json", paper_with("birth_kernel", "\"k0*a*(2-a) - 0.3\""), "A1 fails"},
      {"b1.json", paper_with("dilution_bounds", "[1.2, 2.0]"), "B1 fails"},
  };
  for (const Case& c : cases) {
    const Result r = run(write_model(c.name, c.text).string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.find("nan"), std::string::npos) << c.name << ": " << r.err;
  }
  const Result missing = run(scratch("no_such_model.json").string());
  EXPECT_EQ(missing.code, 2);
  const Result box = run(kPaper + " --spectrum-box=1,-1,3");
  EXPECT_EQ(box.code, 2);
  EXPECT_NE(box.err.find("--spectrum-box"), std::string::npos) << box.err;
}

TEST(AnalyzeModelCli, HelpShowsAnExample) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Example"), std::string::npos);
  EXPECT_NE(r.out.find("--initial-profile"), std::string::npos);
}

}  // namespace analyze_model_cli_test
