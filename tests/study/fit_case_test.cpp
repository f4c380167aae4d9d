// A fit as a sweep's base (study/case_runner.cpp): the base is recognised by
// "estimate" and "data", a case's value reaches the fit (the number of
// samples), its metrics are the fit's estimates, and "certify" is refused.
#include <gtest/gtest.h>

#include <cmath>

#include <yieldtrack/identify/fit.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/study/case_runner.h>
#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {
namespace {

const std::filesystem::path kFit = std::filesystem::path(YIELDTRACK_SOURCE_DIR) / "examples/fit";

Json fit_sweep() {
  Json base = io::read_json_file(kFit / "fit.json");
  base["model"] = (kFit / "model.json").string();
  base["data"] = (kFit / "run1.csv").string();
  base["profiles"] = false;
  base["starts"] = 1;
  return {{"base", base}, {"vary", {{{"path", "samples"}, {"values", {10, 50}}}}}};
}

TEST(FitCase, TheSamplesOfACaseReachTheFit) {
  const SweepSpec spec = parse_sweep_spec(fit_sweep(), kFit);
  ASSERT_TRUE(spec.fit);
  EXPECT_FALSE(spec.pipeline);
  const std::vector<std::string> names = metric_names(spec);
  EXPECT_NE(std::find(names.begin(), names.end(), "estimate.k0.standard_error"), names.end());
  PlantCache plants;
  const CaseResult c = run_case(spec, 0, {Json(10)}, plants);
  ASSERT_EQ(c.status, "ok") << c.message;
  io::FitDocument doc = io::parse_fit(spec.base, kFit);
  doc.spec.options.samples = 10;
  const FitResult direct = fit(doc.spec);
  EXPECT_EQ(direct.samples, 10);
  EXPECT_EQ(c.metrics["estimate.k0.value"].get<double>(), direct.estimates[1].value);
  EXPECT_EQ(c.metrics["estimate.k0.standard_error"].get<double>(),
            direct.estimates[1].standard_error);
  EXPECT_EQ(c.metrics["fit.equilibrium_dilution"].get<double>(), direct.equilibrium_dilution);
}

TEST(FitCase, AFitHasNoCertificate) {
  Json sweep = fit_sweep();
  sweep["certify"] = true;
  EXPECT_THROW(parse_sweep_spec(sweep, kFit), InputError);
}

}  // namespace
}  // namespace yieldtrack::study
