// verify-tracking --plots: the figures of a real verification (the paper's
// trial system, polynomial transition 1 -> 3 over 5, Galerkin plant).
#include <gtest/gtest.h>

#include <algorithm>

#include "svg_inspect.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/report/verification_figures.h>
#include <yieldtrack/tracker/robust_verification.h>

namespace yieldtrack::report {
namespace {

AgeModel paper_model() {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality.formula = "mu";
  spec.birth_kernel.formula = "k0*a*(2-a)";
  spec.output_weight = FunctionSpec{"1", {}, {}, "output_weight"};
  spec.constants = {{"mu", 0.1}, {"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  return build_model(spec);
}

// The transition 1 -> 3 over 5 on `plant`, output every 0.05.
Scenario transition_scenario(const std::string& plant, double horizon) {
  Scenario scenario;
  scenario.model = paper_model();
  scenario.reference = std::make_shared<PolynomialTransitionReference>(1.0, 3.0, 5.0);
  scenario.simulation.horizon = horizon;
  scenario.simulation.output_step = 0.05;
  scenario.plant.plant = plant;
  return scenario;
}

TEST(VerificationFigures, WritesTrackingReferenceAndResidualFigures) {
  Scenario scenario = transition_scenario("galerkin", 8.0);
  scenario.model.units = ModelUnits{std::string("h"), std::string("g/L")};
  const VerificationResult result = verify_tracking(scenario, {true});  // --compare
  testing::TempDir dir;
  const auto files = write_verification_figures(result, scenario, nullptr, dir.path / "plots");
  ASSERT_EQ(files.size(), 3u);
  for (const auto& file : files) {
    const std::string svg = testing::read_text_file(file);
    EXPECT_TRUE(testing::svg_well_formed(svg)) << file;
    EXPECT_LT(std::filesystem::file_size(file), 150000u) << file;  // thinned
  }
  const auto texts = testing::svg_texts(testing::read_text_file(files[0]));
  // --compare draws both plants, the scenario's first; axes carry the model's units
  for (const char* wanted : {"y, galerkin", "D, galerkin", "y, characteristics",
                             "D, characteristics", "no valid certificate: bound omitted",
                             "D_ref = D* - y_ref'/y_ref (D* = 1)", "t [h]", "y [g/L]", "D [1/h]"}) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), wanted), texts.end()) << wanted;
  }
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "t [h]"), 3);  // every panel's axis
}

// With the runs over an uncertainty box, tracking.svg draws the band of y
// over its plants beside y and y_ref.
TEST(VerificationFigures, TrackingFigureDrawsTheBandOverTheBoxsPlants) {
  const Scenario scenario = transition_scenario("characteristics", 6.0);
  const VerificationResult result = verify_tracking(scenario);
  Uncertainty box;
  box.constants = {{"mu", {0.08, 0.12}}};
  BoxSampleOptions sample;
  sample.samples = 1;
  const RobustVerification robust = verify_over_box(scenario, box, sample);
  testing::TempDir dir;
  const auto files =
      write_verification_figures(result, scenario, nullptr, dir.path / "plots", &robust);
  const auto texts = testing::svg_texts(testing::read_text_file(files[0]));
  for (const char* wanted : {"y over the box (3 plants)", "y, characteristics", "y_ref"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), wanted), texts.end()) << wanted;
  const auto plain = write_verification_figures(result, scenario, nullptr, dir.path / "plain");
  const auto plain_texts = testing::svg_texts(testing::read_text_file(plain[0]));
  EXPECT_EQ(std::find(plain_texts.begin(), plain_texts.end(), "y over the box (3 plants)"),
            plain_texts.end());
}

}  // namespace
}  // namespace yieldtrack::report
