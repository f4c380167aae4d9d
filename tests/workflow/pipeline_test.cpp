// run_pipeline on the demo's start-up (examples/pipeline/paper_startup.json):
// plan y_ref: 1 -> 3 in minimum time with margin 0.05 on the paper's model
// (D* = 1, D in [0.5, 1.5]), verify it on the Galerkin and the exact plant,
// certify it. The independent facts: a reference in the class Y with that
// margin has y_ref'/y_ref <= D_max - margin - D* = 0.45, so no start-up can be
// shorter than ln(3)/0.45; the paper's polynomial transition is feasible at
// the same margin in 4.72 time units, so the optimum is no longer; and a
// pipeline that fails its checks writes nothing.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace yieldtrack
