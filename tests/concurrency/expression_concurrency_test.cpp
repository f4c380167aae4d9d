// One compiled expression shared by eight threads: its values over arrays,
// its enclosures (MPFR-rounded), its derivative trees and its breakpoints
// are those of a serial run, bit for bit.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <functional>
#include <vector>

#include "tests/concurrency/parallel.h"
#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

constexpr int kExpressionThreads = 8;

// MPFR keeps its caches (pi, the exponent range) per thread only when built with
// thread-local storage, as Debian's is; the enclosures rely on it.
TEST(ExpressionConcurrency, MpfrIsBuiltThreadSafe) { EXPECT_TRUE(mpfr_buildopt_tls_p()); }

TEST(ExpressionConcurrency, ValuesEnclosuresDerivativesAndBreakpointsAreTheSerialOnes) {
  const Expression f =
      parse_expression("k0*a*(2-a)*exp(-mu*a) + 0.3*sin(pi*a)*abs(a - 1.37) + asinh(a)", "a",
                       {{"k0", 1.5}, {"mu", 0.1}});
  const std::function<std::vector<double>(int)> job = [&](int j) {
    std::vector<double> out;
    std::vector<double> x(300), y(300);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * ((i * 7 + j) % 300) / 300;
    f.evaluate(x, y);
    out.insert(out.end(), y.begin(), y.end());
    const double lo = 0.1 * (j % 10);
    const Interval box = f.enclose({lo, lo + 0.05}, {{"k0", {1.4, 1.6}}});
    out.push_back(box.lo);
    out.push_back(box.hi);
    const Expression d = f.derivative(j % 2 ? "a" : "k0");
    out.push_back(d(lo + 0.3));
    const Interval dbox = d.enclose({lo, lo + 0.05});
    out.push_back(dbox.lo);
    out.push_back(dbox.hi);
    for (const Breakpoint& b : f.breakpoints(0, 2).points) out.push_back(b.at);
    return out;
  };
  const auto serial = testing::run_serially(4 * kExpressionThreads, job);
  const auto parallel = testing::run_in_parallel(kExpressionThreads, 4 * kExpressionThreads, job);
  for (int i = 0; i < 4 * kExpressionThreads; ++i) EXPECT_EQ(parallel[i], serial[i]) << "job " << i;
  EXPECT_NE(serial[0], serial[1]);             // the jobs differ, so equality is not vacuous
  EXPECT_NEAR(serial[0].back(), 1.37, 1e-12);  // the kink, found on every thread
}

}  // namespace
}  // namespace yieldtrack
