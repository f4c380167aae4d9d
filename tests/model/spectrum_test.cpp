// The characteristic roots of the paper's system (docs/equations.md, item 1) and the
// argument-principle count.
#include <gtest/gtest.h>

#include "paper_model.h"
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack {
namespace {

bool holds(const Spectrum& spectrum, std::complex<double> s, double tolerance) {
  for (const auto& root : spectrum.roots)
    if (std::abs(root - s) < tolerance) return true;
  return false;
}

TEST(Spectrum, PaperRootsFoundCountedAndSorted) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  const Spectrum spectrum = compute_spectrum(e);
  EXPECT_TRUE(spectrum.complete);
  EXPECT_EQ(spectrum.counted, static_cast<int>(spectrum.roots.size()));
  ASSERT_GE(spectrum.roots.size(), 5u);
  EXPECT_LT(std::abs(spectrum.roots[0]), 1e-10);
  EXPECT_TRUE(holds(spectrum, {-2.0169, 4.4134}, 1e-4));
  EXPECT_TRUE(holds(spectrum, {-2.0169, -4.4134}, 1e-4));
  EXPECT_TRUE(holds(spectrum, {-2.4935, 7.6160}, 1e-4));
  EXPECT_TRUE(holds(spectrum, {-2.4935, -7.6160}, 1e-4));
  EXPECT_EQ(spectrum.roots[1].imag() > 0, true);
  EXPECT_EQ(spectrum.roots[2], std::conj(spectrum.roots[1]));
  for (std::size_t i = 0; i < spectrum.roots.size(); ++i) {
    const auto s = spectrum.roots[i];
    EXPECT_LT(std::abs(characteristic_integral(e, s) - 1.0), 1e-10) << s;
    EXPECT_GT(s.real(), -10.0);
    EXPECT_LT(std::abs(s.imag()), 40.0);
    if (i > 1) {
      EXPECT_GE(spectrum.roots[i - 1].real(), s.real() - 1e-12);
    }
  }
}

TEST(Spectrum, SmallBoxCountsOnlyItsRoots) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  SpectrumOptions options;
  options.re_min = -2.3;
  options.re_max = 0.5;
  options.im_max = 6.0;
  const Spectrum spectrum = compute_spectrum(e, options);
  EXPECT_EQ(spectrum.counted, 3);  // 0 and -2.0169 +- 4.4134j
  EXPECT_TRUE(spectrum.complete);
}

}  // namespace
}  // namespace yieldtrack
