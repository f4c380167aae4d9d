// The spectrum with default options at any scale of the age axis, against
// two independent facts:
//   scaling law  the paper's model rescaled in age by c (A -> cA,
//                mu -> mu/c, k(a) -> k(a/c)/c) has D* -> D*/c and spectrum s/c;
//   root count   the number of roots inside a circle, by the trapezoidal rule
//                for (1/2 pi j) contour-integral F'/F ds on the circle (a contour
//                and a method that compute_spectrum does not use).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack {
namespace {

using Complex = std::complex<double>;

ModelSpec scaled_paper(double c) {
  ModelSpec spec;
  spec.age_max = 2 * c;
  spec.mortality = {"mu", {}, {}, "mortality"};
  spec.birth_kernel = {"k0 * (a/c) * (2 - a/c) / c", {}, {}, "birth_kernel"};
  spec.output_weight = {"1", {}, {}, "output_weight"};
  spec.constants = {{"mu", 0.1 / c}, {"k0", 2.0}, {"c", c}};
  spec.dilution_min = 0.5 / c;
  spec.dilution_max = 1.5 / c;
  spec.calibrate = Calibration{"k0", 1.0 / c};
  return spec;
}

// Roots of F inside |s - centre| < radius by the argument principle, with
// F'(s) = -int a k~ e^{-s a} by a centred difference of characteristic_integral.
int count_in_circle(const Equilibrium& e, Complex centre, double radius) {
  const int n = 512;  // trapezoidal rule on a circle: error e^{-0.28 n} here
  Complex total = 0;
  for (int i = 0; i < n; ++i) {
    const Complex u = std::polar(1.0, 2 * std::numbers::pi * i / n);
    const Complex s = centre + radius * u, h = 1e-6 * radius * u;
    const Complex f = characteristic_integral(e, s) - 1.0;
    const Complex df =
        (characteristic_integral(e, s + h) - characteristic_integral(e, s - h)) / (2.0 * h);
    total += df / f * radius * u;  // F'/F ds/dtheta, ds = j radius u dtheta
  }
  const double turns = (total / static_cast<double>(n)).real();
  return static_cast<int>(std::lround(turns));
}

class SpectrumScale : public ::testing::TestWithParam<double> {};

TEST_P(SpectrumScale, DefaultBoxFindsThePaperRootsDividedByC) {
  static const Equilibrium paper = Equilibrium::compute(build_model(scaled_paper(1.0)));
  static const Spectrum reference = compute_spectrum(paper);
  const double c = GetParam();
  const Equilibrium e = Equilibrium::compute(build_model(scaled_paper(c)));
  EXPECT_NEAR(e.dilution() * c, 1.0, 1e-10);
  const Spectrum s = compute_spectrum(e);
  ASSERT_TRUE(s.complete);
  ASSERT_EQ(s.roots.size(), reference.roots.size());
  ASSERT_GE(s.roots.size(), 5u);  // 0 and at least two conjugate pairs (Galerkin's default)
  for (std::size_t i = 1; i < s.roots.size(); ++i)
    EXPECT_LT(std::abs(s.roots[i] * c - reference.roots[i]), 1e-8 * std::abs(reference.roots[i]))
        << "c = " << c << ", root " << i;
  EXPECT_NEAR(s.box.re_min * c, -10.0, 1e-12);
  EXPECT_NEAR(s.box.im_max * c, 40.0, 1e-12);
}

TEST_P(SpectrumScale, RootsInsideACircleMatchAnIndependentCount) {
  const double c = GetParam();
  const Equilibrium e = Equilibrium::compute(build_model(scaled_paper(c)));
  const Spectrum s = compute_spectrum(e);
  // A circle through none of the roots: centre -3/c, radius 6/c (the paper's
  // roots have |s + 3| = 3, 4.53 and 7.63).
  const Complex centre(-3.0 / c, 0.0);
  const double radius = 6.0 / c;
  int inside = 0;
  for (Complex r : s.roots) inside += std::abs(r - centre) < radius;
  EXPECT_EQ(inside, 3);  // 0 and -2.0169 +- 4.4134j
  EXPECT_EQ(count_in_circle(e, centre, radius), inside);
}

// Newton from spread starts and the subdivision alone (a second way to
// locate the counted roots) find the same roots.
TEST_P(SpectrumScale, NewtonStartsAndSubdivisionFindTheSameRoots) {
  const double c = GetParam();
  const Equilibrium e = Equilibrium::compute(build_model(scaled_paper(c)));
  SpectrumOptions subdivision;
  subdivision.newton_first = false;
  const Spectrum fast = compute_spectrum(e), reference = compute_spectrum(e, subdivision);
  ASSERT_TRUE(fast.complete && reference.complete);
  ASSERT_EQ(fast.roots.size(), reference.roots.size());
  for (std::size_t i = 0; i < fast.roots.size(); ++i)
    EXPECT_LT(std::abs(fast.roots[i] - reference.roots[i]),
              1e-10 * std::max(1.0 / c, std::abs(reference.roots[i])))
        << i << ": " << fast.roots[i] << " vs " << reference.roots[i];
}

INSTANTIATE_TEST_SUITE_P(AgeUnits, SpectrumScale, ::testing::Values(0.005, 1.0, 50.0, 500.0));

}  // namespace
}  // namespace yieldtrack
