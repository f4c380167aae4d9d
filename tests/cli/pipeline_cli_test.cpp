// `yieldtrack pipeline` end to end on the default example (the paper's trial
// system, start-up 1 -> 3): every output is written, the summary agrees with
// the certificate and the reference files, bad input exits with code 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

namespace pipeline_cli_test {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

// `redirect` is appended to the command line (default: stderr into the output).
CommandRun run(const std::string& arguments, const std::string& redirect = " 2>&1") {
  const std::string command = std::string(YIELDTRACK_CLI) + " " + arguments + redirect;
  CommandRun result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

struct TempDir {
  TempDir() {
    path = fs::temp_directory_path() / ("yieldtrack-pipeline-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

const std::string kExample =
    std::string(YIELDTRACK_SOURCE_DIR) + "/examples/pipeline/paper_startup.json";

TEST(PipelineCli, DefaultExampleWritesEveryOutputConsistently) {
  TempDir dir;
  const fs::path out = dir.path / "out";
  const CommandRun r =
      run("pipeline " + kExample + " --out-dir " + out.string() + " --quiet --csv", " 2>/dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file :
       {"reference.json", "certificate.json", "result.json", "result_galerkin.json", "summary.json",
        "summary.md", "tracking.svg", "reference.svg", "residual.svg",
        "tracking_characteristics.csv", "tracking_galerkin.csv", "reference.csv"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_NE(r.output.find("summary: " + (out / "summary.md").string()), std::string::npos)
      << r.output;
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  const auto certificate = nlohmann::json::parse(read(out / "certificate.json"));
  const auto reference = nlohmann::json::parse(read(out / "reference.json"));
  EXPECT_EQ(summary["certificate"]["rate"], certificate["rate"]);
  EXPECT_EQ(summary["certificate"]["binding"], certificate["binding"]);
  EXPECT_TRUE(summary["plan"]["in_class"].get<bool>());
  EXPECT_EQ(reference["type"], "bspline_log");
  // min_time with margin 0.05: the hull certificate bounds the coefficients
  // of v' by 0.45; a cubic joined C2 to constant ends has its first two and
  // last two v' coefficients zero, and the quadratic B-splines of v' on 16
  // equal spans integrate to h/3, 2h/3, h, ..., h, 2h/3, h/3 (h = T/16). So
  // ln 3 = int v' <= 0.45 (T - 2h): the least duration is T = 8 ln 3 / (7 0.45).
  const double duration = summary["plan"]["horizon"].get<double>();
  const double least = 8 * std::log(3.0) / (7 * 0.45);
  EXPECT_GE(duration, least * (1 - 1e-9));
  EXPECT_NEAR(duration, least, 1e-4 * least);
  // Tracked to convergence on both plants; the exact plant is the reference.
  ASSERT_EQ(summary["plants"].size(), 2u);
  for (const auto& plant : summary["plants"]) {
    EXPECT_LT(plant["final_abs_log_error"].get<double>(), 1e-6) << plant.dump();
  }
  const std::string md = read(out / "summary.md");
  for (const char* piece : {"![", "(tracking.svg)", "(reference.svg)", "(residual.svg)",
                            "validity class", "Certified rate L(y_ref)"}) {
    EXPECT_NE(md.find(piece), std::string::npos) << piece;
  }
  // The CSV has one row per output time (horizon 20, step 0.02) and a header.
  const std::string csv = read(out / "tracking_characteristics.csv");
  EXPECT_EQ(csv.rfind("t,y,y_ref,dilution,feedforward,z1,z2,log_error\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1001);
}

TEST(PipelineCli, ProgressGoesToStderrUnlessQuiet) {
  TempDir dir;
  const CommandRun loud =
      run("pipeline " + kExample + " --out-dir " + (dir.path / "a").string(), " 2>&1 >/dev/null");
  EXPECT_EQ(loud.exit_code, 0);
  EXPECT_NE(loud.output.find("pipeline: ["), std::string::npos) << loud.output;
  const CommandRun quiet =
      run("pipeline " + kExample + " --quiet --out-dir " + (dir.path / "b").string(),
          " 2>&1 >/dev/null");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
}

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(PipelineCli, BadInputNamesTheFieldAndExitsWith2) {
  TempDir dir;
  const std::string model = std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/model.json";
  const std::string plan =
      R"({"model": ")" + model +
      R"(", "kind": "transition", "from": 1, "to": 3, "objective": "min_time", "margin": 0.05})";
  const struct {
    std::string json, field;
  } cases[] = {
      {R"({"plan": )" + plan + R"(, "colour": 1})", "colour"},
      {R"({"simulation": {"horizon": 5}})", "plan"},
      {R"({"plan": )" + plan + R"(, "simulation": {"horizon": -1}})", "simulation.horizon"},
      {R"({"plan": )" + plan + R"(, "plants": ["upwind-ish"]})", "plants[0]"},
      {R"({"plan": )" + plan + R"(, "controller": {"gamma": 0}})", "controller.gamma"},
      {R"({"plan": "no-such-plan.json"})", "plan"},
  };
  for (const auto& c : cases) {
    const fs::path file = dir.path / "bad.json";
    write(file, c.json);
    const CommandRun r =
        run("pipeline " + file.string() + " --quiet --out-dir " + (dir.path / "out").string());
    EXPECT_EQ(r.exit_code, 2) << c.json << "\n" << r.output;
    EXPECT_NE(r.output.find(c.field), std::string::npos) << c.json << "\n" << r.output;
  }
}

}  // namespace pipeline_cli_test
