// Sweep designs: the grid is the product in order; Monte Carlo values follow
// their distributions; a Latin hypercube puts exactly one sample in every
// stratum of every parameter; a case's values depend only on (seed, index).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/study/design.h>

namespace yieldtrack::study {
namespace {

SweepSpec spec_with(const std::string& vary, const std::string& design, long samples) {
  Json json = Json::parse(R"({"vary": )" + vary + R"(, "design": ")" + design + "\"}");
  json["base"] = testing::small_scenario();
  if (design != "grid") json["samples"] = samples, json["seed"] = 7;
  return parse_sweep_spec(json, ".");
}

TEST(Design, GridIsTheProductWithTheLastParameterFastest) {
  const SweepSpec spec = spec_with(
      R"([{"path": "controller.gamma", "values": [1, 2]},
          {"path": "reference.duration", "range": [3, 5], "count": 3}])",
      "grid", 0);
  ASSERT_EQ(spec.case_count(), 6);
  const std::vector<std::vector<double>> expected{{1, 3}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {2, 5}};
  for (long i = 0; i < 6; ++i) {
    const auto values = case_values(spec, i);
    EXPECT_EQ(values[0].get<double>(), expected[i][0]);
    EXPECT_EQ(values[1].get<double>(), expected[i][1]);
  }
}

TEST(Design, MonteCarloFollowsTheDistributionsAndIsOrderFree) {
  const long n = 4000;
  const SweepSpec spec = spec_with(
      R"([{"path": "controller.gamma", "uniform": [1, 3]},
          {"path": "reference.duration", "normal": [4, 0.5]},
          {"path": "reference.to", "lognormal": [0.5, 0.2]}])",
      "monte_carlo", n);
  double mean_u = 0, below = 0, mean_log = 0;
  for (long i = 0; i < n; ++i) {
    const auto v = case_values(spec, i);
    mean_u += v[0].get<double>() / n;
    below += v[1].get<double>() < 4.5 ? 1.0 / n : 0.0;  // P(N < mean + sd) = 0.8413
    mean_log += std::log(v[2].get<double>()) / n;
  }
  EXPECT_NEAR(mean_u, 2.0, 4 * (2 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(below, 0.841345, 4 * std::sqrt(0.84 * 0.16 / n));
  EXPECT_NEAR(mean_log, 0.5, 4 * 0.2 / std::sqrt(n));
  // Case 123's values do not depend on which cases were drawn before it.
  EXPECT_EQ(case_values(spec, 123), case_values(spec, 123));
  EXPECT_NE(case_values(spec, 123), case_values(spec, 124));
}

TEST(Design, LatinHypercubeHasOneSampleInEveryStratum) {
  const long n = 50;
  const SweepSpec spec = spec_with(
      R"([{"path": "controller.gamma", "uniform": [1, 3]},
          {"path": "reference.duration", "uniform": [3, 5]}])",
      "latin_hypercube", n);
  const auto strata = latin_strata(spec);
  for (int j = 0; j < 2; ++j) {
    std::set<long> seen;
    const double lo = j == 0 ? 1 : 3;
    for (long i = 0; i < n; ++i) {
      const double v = case_values(spec, i, strata)[j].get<double>();
      seen.insert(static_cast<long>(std::floor((v - lo) / 2.0 * n)));
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(n)) << "parameter " << j;
  }
}

}  // namespace
}  // namespace yieldtrack::study
