// One memo of B3 margins asked by 8 threads at once for overlapping sigmas
// (more than it remembers, so that threads also forget and recompute) gives
// every thread the margins a serial b3_margin computes.
#include <gtest/gtest.h>

#include "tests/concurrency/formula_model.h"
#include "tests/concurrency/parallel.h"
#include <yieldtrack/tracker/b3_margin.h>

namespace yieldtrack {
namespace {

TEST(B3MarginConcurrency, EightThreadsSharingAMemoGetTheSerialMargins) {
  const auto eq =
      std::make_shared<const Equilibrium>(Equilibrium::compute(testing::formula_model()));
  const B3MarginMemo memo(eq, 3);
  const auto sigma = [](int i) { return 0.05 * (1 + i % 5); };
  const std::function<B3Margin(int)> shared = [&](int i) { return memo.at(sigma(i)); };
  const std::function<B3Margin(int)> serial = [&](int i) { return b3_margin(*eq, sigma(i)); };
  const int count = 40;
  const std::vector<B3Margin> parallel = testing::run_in_parallel(8, count, shared);
  const std::vector<B3Margin> expected = testing::run_serially(count, serial);
  for (int i = 0; i < count; ++i) {
    EXPECT_EQ(parallel[i].value, expected[i].value) << i;
    EXPECT_EQ(parallel[i].error_bound, expected[i].error_bound) << i;
    EXPECT_EQ(parallel[i].lambda, expected[i].lambda) << i;
  }
}

}  // namespace
}  // namespace yieldtrack
