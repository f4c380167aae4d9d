// run_pipeline on the demo's start-up (examples/pipeline/paper_startup.json):
// plan y_ref: 1 -> 3 in minimum time with margin 0.05 on the paper's model
// (D* = 1, D in [0.5, 1.5]), verify it on the Galerkin and the exact plant,
// certify it. The independent facts: a reference in the class Y with that
// margin has y_ref'/y_ref <= D_max - margin - D* = 0.45, so no start-up can be
// shorter than ln(3)/0.45; the paper's polynomial transition is feasible at
// the same margin in 4.72 time units, so the optimum is no longer; and a
// pipeline that fails its checks writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/workflow/pipeline.h>

namespace yieldtrack {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(YIELDTRACK_SOURCE_DIR) / "examples/pipeline/paper_startup.json";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("yieldtrack_workflow_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Pipeline, StartupIsShortestInTheClassTrackedAndCertified) {
  workflow::PipelineOptions options;
  options.out_dir = scratch("startup");
  const workflow::PipelineResult r =
      workflow::run_pipeline(io::load_pipeline_file(kExample), options);

  ASSERT_TRUE(r.plan.summary.ok) << r.plan.summary.message;
  const double duration = r.plan.summary.objective;
  EXPECT_GE(duration, std::log(3.0) / 0.45 - 1e-9);
  EXPECT_LT(duration, 4.72);
  EXPECT_LE(r.plan.summary.sup_ratio, 0.45 + 1e-9);
  EXPECT_TRUE(r.validity.in_class) << r.validity.message;

  ASSERT_EQ(r.verifications.size(), 2u);  // galerkin, characteristics (the exact plant)
  for (const VerificationResult& v : r.verifications) {
    ASSERT_FALSE(v.run.log_error.empty());
    EXPECT_LT(std::abs(v.run.log_error.back()), 1e-6);
    for (std::size_t i = 0; i < v.run.t.size(); ++i) {  // D stays in [D_min, D_max]
      EXPECT_GE(v.run.dilution[i], 0.5 - 1e-12);
      EXPECT_LE(v.run.dilution[i], 1.5 + 1e-12);
    }
  }
  EXPECT_TRUE(r.certificate.valid);
  EXPECT_GT(r.certificate.rate, 0);
  EXPECT_LE(r.certificate.rate, r.certificate.rate_supremum);
  EXPECT_TRUE(fs::exists(options.out_dir / "summary.md"));
  fs::remove_all(options.out_dir);
}

TEST(Pipeline, ANegativeInitialProfileIsRefusedAndNothingIsWritten) {
  io::Json spec = io::read_json_file(kExample);
  spec["initial_profile"] = "-exp(-a)";  // breaks A3
  workflow::PipelineOptions options;
  options.out_dir = scratch("refused");
  try {
    workflow::run_pipeline(io::parse_pipeline(spec, kExample.parent_path(), kExample.string()),
                           options);
    ADD_FAILURE() << "a negative initial profile was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial_profile"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(options.out_dir));
}

// Over a box, the pipeline runs each of its plants on the box's plants. With
// x0 = x* of each plant (the trial span), the 2-pair Galerkin model's output
// is the exact plant's (docs/galerkin.md): the two bands, computed on the
// Galerkin and on the exact plants of the box, agree to 1e-8 relative
// (3e-10 measured), a check of each against a second method.
TEST(Pipeline, BoxBandsOfTheGalerkinAndTheExactPlantsAgree) {
  const fs::path plan = fs::path(YIELDTRACK_SOURCE_DIR) / "examples/planner/startup_robust.json";
  const io::Json spec = {{"plan", plan.string()},
                         {"initial_profile", {{"equilibrium", 1.0}}},
                         {"controller", {{"gamma", 2}, {"l1", 4}, {"l2", 8}}},
                         {"simulation", {{"horizon", 10}, {"output_step", 0.05}}},
                         {"plants", {"galerkin", "characteristics"}}};
  workflow::PipelineOptions options;
  options.out_dir = scratch("box");
  options.box.samples = 2;
  const workflow::PipelineResult r =
      workflow::run_pipeline(io::parse_pipeline(spec, plan.parent_path(), "box"), options);
  ASSERT_TRUE(r.box);
  ASSERT_EQ(r.box->runs.size(), 2u);
  EXPECT_EQ(r.box->certificate.plants, 6);  // 4 vertices and 2 samples
  const RobustVerification& galerkin = r.box->runs[0];
  const RobustVerification& exact = r.box->runs[1];
  ASSERT_EQ(galerkin.t, r.verifications[0].run.t);
  ASSERT_EQ(exact.t, r.verifications[1].run.t);
  double widest = 0;
  for (std::size_t k = 0; k < exact.t.size(); ++k) {
    EXPECT_NEAR(galerkin.y_min[k], exact.y_min[k], 1e-8 * exact.y_min[k]) << exact.t[k];
    EXPECT_NEAR(galerkin.y_max[k], exact.y_max[k], 1e-8 * exact.y_max[k]) << exact.t[k];
    widest = std::max(widest, exact.y_max[k] - exact.y_min[k]);
  }
  EXPECT_GT(widest, 1e-3);  // the box's plants differ
  // The line says what the certificate over the box is: here, proven.
  EXPECT_NE(r.box->line.find("proven for the box: L >= "), std::string::npos) << r.box->line;
  fs::remove_all(options.out_dir);
}

}  // namespace
}  // namespace yieldtrack
