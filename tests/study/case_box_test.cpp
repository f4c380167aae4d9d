// box_certificates: a sweep case's certificates over its box, with the box's
// plants' analyses shared across cases, against certify_over_box computing
// every plant from scratch (a second method); a plant outside B1 refused as
// certify_over_box refuses it. On the paper's model (constant mortality mu,
// k0 calibrated to D* = 1 at mu = 0.1) D*(mu) = 1.1 - mu in closed form.
#include "study/case_box.h"

#include <gtest/gtest.h>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::study {
namespace {

Scenario boxed_scenario(double mu_hi, double gamma) {
  io::Json json = testing::small_scenario();
  json["initial_profile"] = {{"equilibrium", 1.0}};
  json["controller"]["gamma"] = gamma;
  json["uncertainty"] = {{"constants", {{"mu", {0.09, mu_hi}}}}};
  return io::parse_scenario(json, ".");
}

TEST(CaseBox, SharedAnalysesGiveTheCertificatesOfCertifyOverBox) {
  BoxSampleOptions sample;
  sample.samples = 3, sample.seed = 5;
  PlantCache plants;
  for (double gamma : {0.5, 2.0, 4.0}) {
    const Scenario s = boxed_scenario(0.11, gamma);
    const BoxCertificates shared = box_certificates(s, sample, "plant", "validity", plants);
    const RobustCertificate alone = certify_over_box(s, *s.uncertainty, {}, sample);
    EXPECT_EQ(shared.plants, alone.plants) << gamma;
    EXPECT_EQ(shared.plants, 2 + 3);
    EXPECT_EQ(shared.certified, alone.certified) << gamma;
    EXPECT_EQ(shared.worst_rate, alone.worst_rate) << gamma;  // the same digits
    EXPECT_GT(shared.worst_rate, 0) << gamma;
  }
  EXPECT_EQ(plants.size(), 5u);  // each plant of the box analysed once for the three gains
}

TEST(CaseBox, APlantOutsideB1IsRefusedAsCertifyOverBoxRefusesIt) {
  // mu = 0.7: D* = 1.1 - 0.7 = 0.4 < D_min = 0.5.
  const Scenario s = boxed_scenario(0.7, 2.0);
  BoxSampleOptions sample;
  sample.samples = 0;
  std::string alone;
  try {
    certify_over_box(s, *s.uncertainty, {}, sample);
  } catch (const InputError& e) {
    alone = e.what();
  }
  PlantCache plants;
  try {
    box_certificates(s, sample, "plant", "validity", plants);
    FAIL() << "certified a plant outside B1";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "uncertainty");
    EXPECT_NE(std::string(e.what()).find("the plant at mu = 0.7 cannot be certified"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.what(), alone);
  }
}

}  // namespace
}  // namespace yieldtrack::study
