// The certificate over an uncertainty box against the certificates of its
// plants computed one at a time in the test: worst_rate is their minimum and
// worst_at the plant where it is attained; the sample is the box's vertices
// then seeded interior plants; threads do not change the numbers.
#include <gtest/gtest.h>

#include <memory>

#include "tests/tracker/paper_box.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack {
namespace {

// The paper's system without calibration (k0 = 2.0004, D* near 1), the
// paper's start-up 1 -> 3 in 5 time units.

TEST(RobustCertificate, WorstRateIsTheLeastRateOfTheSampledPlants) {
  const Scenario scenario = testing::paper_startup_scenario();
  BoxSampleOptions options;
  options.samples = 6, options.threads = 2;
  options.proof.max_boxes = 0;  // the sample alone (the proof: box_certificate_test.cpp)
  const RobustCertificate robust =
      certify_over_box(scenario, testing::paper_k0_mu_box(), {}, options);
  const std::vector<Constants> plants = box_plants(testing::paper_k0_mu_box(), 6, options.seed);
  ASSERT_EQ(robust.plants, 10);
  ASSERT_EQ(plants.size(), 10u);
  double least = 1e300;
  Constants least_at;
  int certified = 0;
  for (std::size_t i = 0; i < plants.size(); ++i) {
    Scenario one = scenario;
    one.plant_model = model_at(scenario.model, plants[i]);
    const Certificate c = certify_scenario(one).certificate;
    const double rate = c.valid ? c.rate : 0.0;
    EXPECT_EQ(robust.each[i].rate, rate) << i;
    certified += c.valid ? 1 : 0;
    if (rate < least) least = rate, least_at = plants[i];
  }
  EXPECT_EQ(robust.worst_rate, least);
  EXPECT_EQ(robust.worst_at, least_at);
  EXPECT_EQ(robust.certified, certified);
  EXPECT_GT(robust.worst_rate, 0);  // a box that is certified everywhere sampled
  EXPECT_FALSE(robust.proven);
  EXPECT_NE(robust.message.find(
                "certified on 10 sampled plants, not proven for the box (proof not tried)"),
            std::string::npos)
      << robust.message;
  // One thread gives the same numbers.
  options.threads = 1;
  EXPECT_EQ(certify_over_box(scenario, testing::paper_k0_mu_box(), {}, options).worst_rate,
            robust.worst_rate);
}

TEST(RobustCertificate, SampleIsTheVerticesThenSeededInteriorPlants) {
  const std::vector<Constants> plants = box_plants(testing::paper_k0_mu_box(), 20, 7);
  ASSERT_EQ(plants.size(), 24u);
  EXPECT_EQ(plants[0].at("k0"), 1.95);
  EXPECT_EQ(plants[0].at("mu"), 0.08);
  EXPECT_EQ(plants[3].at("k0"), 2.05);
  EXPECT_EQ(plants[3].at("mu"), 0.12);
  for (std::size_t i = 4; i < plants.size(); ++i) {
    EXPECT_GT(plants[i].at("k0"), 1.95);
    EXPECT_LT(plants[i].at("k0"), 2.05);
  }
  EXPECT_EQ(box_plants(testing::paper_k0_mu_box(), 20, 7)[10], plants[10]);
  EXPECT_NE(box_plants(testing::paper_k0_mu_box(), 20, 8)[10], plants[10]);
}

}  // namespace
}  // namespace yieldtrack
