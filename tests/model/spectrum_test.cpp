// The characteristic roots of the paper's system (docs/equations.md, item 1) and the
// argument-principle count.
#include <gtest/gtest.h>

#include <cmath>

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

// The rightmost non-zero root of the default box, by the whole search: the
// spectral gap |Re s1|.
std::complex<double> rightmost_nonzero(const Spectrum& spectrum) {
  std::complex<double> best(-HUGE_VAL, 0.0);
  for (const auto& s : spectrum.roots)
    if (std::abs(s) > 1e-8 && s.real() > best.real()) best = s;
  return best;
}

// rightmost_roots searches only the right part of the box; its rightmost
// root must be the whole box's, for kernels whose spectra lie differently
// (broad, concentrated around a = 1, growing, flat).
TEST(Spectrum, RightmostRootsHoldTheWholeBoxsRightmostRoot) {
  for (const char* kernel : {"k0*a*(2-a)", "k0*exp(-20*(a-1)^2)", "k0*a^3", "k0"}) {
    ModelSpec spec = testing::paper_spec();
    spec.birth_kernel = testing::formula_spec(kernel, "birth_kernel");
    const Equilibrium e = Equilibrium::compute(build_model(spec));
    const Spectrum whole = compute_spectrum(e), part = rightmost_roots(e);
    ASSERT_TRUE(whole.complete && part.complete) << kernel;
    EXPECT_TRUE(part.rightmost_only) << kernel;
    EXPECT_GT(part.box.re_min, whole.box.re_min) << kernel;
    EXPECT_LT(part.roots.size(), whole.roots.size()) << kernel;
    const auto a = rightmost_nonzero(whole), b = rightmost_nonzero(part);
    EXPECT_LT(std::abs(a - b), 1e-10 * std::abs(a)) << kernel << ": " << a << " vs " << b;
    for (const auto& s : whole.roots) {  // the part holds every root of the whole right of it
      if (s.real() > part.box.re_min) {
        EXPECT_TRUE(holds(part, s, 1e-10)) << kernel << " " << s;
      }
    }
  }
}

// No root but s = 0 where Newton looks (the box far too flat): the whole box is searched.
TEST(Spectrum, RightmostRootsSearchTheWholeBoxWhenNewtonFindsNoRoot) {
  const Equilibrium e = Equilibrium::compute(build_model(testing::paper_spec()));
  SpectrumOptions flat;
  flat.im_max = 1.0;
  const Spectrum part = rightmost_roots(e, flat), whole = compute_spectrum(e, flat);
  EXPECT_FALSE(part.rightmost_only);
  EXPECT_EQ(part.box.re_min, whole.box.re_min);
  EXPECT_EQ(part.roots, whole.roots);
}

}  // namespace
}  // namespace yieldtrack
