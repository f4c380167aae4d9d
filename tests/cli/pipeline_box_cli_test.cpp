// `yieldtrack pipeline` over an uncertainty box against `certify` and
// `verify-tracking` run on the same scenario and box: the pipeline's robust
// blocks are those commands' blocks, number for number; its summary line
// names the box and the counts and says that the certificate is a sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_run.h"

namespace pipeline_box_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;
using yieldtrack::testing::run_cli;
using yieldtrack::testing::scratch_folder;

const fs::path kExamples = fs::path(YIELDTRACK_SOURCE_DIR) / "examples";

void write_json(const fs::path& file, const json& value) { std::ofstream(file) << value.dump(2); }

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

// The start-up of examples/planner/startup_robust.json (k0 in [2.9, 3.1],
// m1 in [0.45, 0.55]) on the exact plant, 12 h.
json box_pipeline() {
  return {{"plan", (kExamples / "planner" / "startup_robust.json").string()},
          {"initial_profile", {{"equilibrium", 1.0}}},
          {"controller", {{"gamma", 2}, {"l1", 4}, {"l2", 8}}},
          {"simulation", {{"horizon", 12}, {"output_step", 0.05}}},
          {"plants", {"characteristics"}}};
}

// The scenario of the pipeline's run: its model, x0, controller and
// simulation, the reference it planned, the capacity bounds [from, to] it
// measures, and the box.
json same_scenario(const fs::path& reference, const json& box) {
  return {{"model", (kExamples / "fit" / "model.json").string()},
          {"initial_profile", {{"equilibrium", 1.0}}},
          {"reference", {{"type", "file"}, {"path", reference.string()}}},
          {"controller", {{"gamma", 2}, {"l1", 4}, {"l2", 8}}},
          {"simulation", {{"plant", "characteristics"}, {"horizon", 12}, {"output_step", 0.05}}},
          {"production", {{"bounds", {{"y_min", 1.0}, {"y_max", 3.0}}}}},
          {"uncertainty", box}};
}

// `yieldtrack pipeline` on `spec`, written into `dir`, with outputs in dir/`out`.
yieldtrack::testing::CliResult run_pipeline(const fs::path& dir, const json& spec,
                                            const std::string& out, const std::string& options) {
  write_json(dir / "pipeline.json", spec);
  return run_cli(dir, "pipeline " + (dir / "pipeline.json").string() + " --out-dir " +
                          (dir / out).string() + " --quiet " + options);
}

const json kBox = {{"constants", {{"k0", {2.9, 3.1}}, {"m1", {0.45, 0.55}}}}};

TEST(PipelineBoxCli, RobustBlocksAreThoseOfCertifyAndVerifyTracking) {
  const fs::path dir = scratch_folder("pipeline_box");
  const auto pipeline = run_pipeline(dir, box_pipeline(), "out", "--samples 3 --seed 7");
  ASSERT_EQ(pipeline.code, 0) << pipeline.out;
  write_json(dir / "scenario.json", same_scenario(dir / "out" / "reference.json", kBox));
  const auto certify =
      run_cli(dir, "certify " + (dir / "scenario.json").string() + " --output " +
                       (dir / "certificate.json").string() + " --samples 3 --seed 7");
  ASSERT_EQ(certify.code, 0) << certify.out;
  const auto verify =
      run_cli(dir, "verify-tracking " + (dir / "scenario.json").string() + " --output " +
                       (dir / "result.json").string() + " --samples 3 --seed 7");
  ASSERT_EQ(verify.code, 0) << verify.out;

  const json from_pipeline = read_json(dir / "out" / "certificate.json")["robust"];
  const json from_certify = read_json(dir / "certificate.json")["robust"];
  ASSERT_TRUE(from_certify.is_object());
  EXPECT_EQ(from_pipeline, from_certify);
  EXPECT_EQ(from_certify["plants"], 7);  // 4 vertices and 3 samples
  const json runs_pipeline = read_json(dir / "out" / "result.json")["robust"];
  const json runs_verify = read_json(dir / "result.json")["robust"];
  ASSERT_TRUE(runs_verify.is_object());
  EXPECT_EQ(runs_pipeline, runs_verify);
  EXPECT_EQ(runs_verify["band"]["t"].size(), 241u);  // 12 h every 0.05 h

  // One line: the plan's box and proof, the certificate's counts and that it is a sample.
  const std::string line = "robust class Y proven for the box k0 ∈ [2.9, 3.1], m1 ∈ [0.45, 0.55]";
  const std::size_t at = pipeline.out.find(line);
  ASSERT_NE(at, std::string::npos) << pipeline.out;
  const std::string printed = pipeline.out.substr(at, pipeline.out.find('\n', at) - at);
  const std::string counts = "certified for " +
                             std::to_string(from_certify["certified"].get<int>()) +
                             " of 7 plants; worst L = ";
  EXPECT_NE(printed.find(counts), std::string::npos) << printed;
  EXPECT_NE(printed.find(from_certify["message"].get<std::string>()), std::string::npos)
      << printed;  // certify's own words: proven for the box, or not and why
  EXPECT_NE(pipeline.out.find("over the box's 7 plants"), std::string::npos) << pipeline.out;
}

// The pipeline's own block replaces the plan's: the plan, the certificate and
// the runs are over k0 in [2.95, 3.05] alone.
TEST(PipelineBoxCli, ThePipelinesBlockReplacesThePlans) {
  const fs::path dir = scratch_folder("pipeline_own_box");
  json spec = box_pipeline();
  spec["uncertainty"] = {{"constants", {{"k0", {2.95, 3.05}}}}};
  const auto r = run_pipeline(dir, spec, "out", "--samples 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("robust class Y proven for the box k0 ∈ [2.95, 3.05] (D* ∈"),
            std::string::npos)
      << r.out;
  const json robust = read_json(dir / "out" / "certificate.json")["robust"];
  EXPECT_EQ(robust["plants"], 3);  // 2 vertices and 1 sample
  EXPECT_EQ(robust["worst_at"].size(), 1u);
  const json reference = read_json(dir / "out" / "reference.json");
  EXPECT_EQ(reference["report"]["uncertainty"]["constants"]["k0"], json({2.95, 3.05}));
}

TEST(PipelineBoxCli, BadBoxAndSampleOptionsExitWith2NamingThem) {
  const fs::path dir = scratch_folder("pipeline_bad_box");
  json spec = box_pipeline();
  spec["uncertainty"] = {{"constants", {{"zz", {1, 2}}}}};
  const auto unknown = run_pipeline(dir, spec, "out", "");
  EXPECT_EQ(unknown.code, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("uncertainty.constants.zz"), std::string::npos) << unknown.out;
  const auto samples = run_pipeline(dir, box_pipeline(), "out2", "--samples -1");
  EXPECT_EQ(samples.code, 2) << samples.out;
  EXPECT_NE(samples.out.find("--samples"), std::string::npos) << samples.out;
  EXPECT_FALSE(fs::exists(dir / "out2" / "summary.md"));
}

}  // namespace pipeline_box_cli_test
