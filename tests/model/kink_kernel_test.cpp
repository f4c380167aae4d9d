// A birth kernel with a kink off every panel boundary, k = k0 a (2 - a)
// (0.2 + |a - 1.37|), and one with a jump, k0 a (a < 1.43): the kink is a
// panel boundary of every quadrature, so D*, the calibrated k0 and the B3
// integral agree to 1e-10 with adaptive Gauss-Kronrod quadrature split at the
// kink (written here, independent of the model's rules); the jump is refused
// (A1 asks for k continuous). The Riemann enclosure of the weighted B3
// integral contains that quadrature, and within 1e-7 of 1 it does not prove it < 1.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <vector>

#include "tests/model/input_error.h"
#include "tests/model/paper_model.h"
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/b3_enclosure.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {
namespace {

constexpr double kKink = 1.37, kMu = 0.1;

double kernel(double k0, double a) { return k0 * a * (2 - a) * (0.2 + std::abs(a - kKink)); }

// The integral of f over [lo, hi] split at the kink (and at `more`), each piece adaptively.
template <class F>
double integral(F f, double lo, double hi, std::vector<double> more = {}) {
  more.push_back(kKink);
  std::vector<double> cuts{lo};
  for (double c : more)
    if (c > lo && c < hi) cuts.push_back(c);
  cuts.push_back(hi);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, cuts[i], cuts[i + 1],
                                                                         15, 1e-15);
  return sum;
}

double lotka_sharpe(double k0, double d) {
  return integral([&](double a) { return kernel(k0, a) * std::exp(-(d + kMu) * a); }, 0, 2);
}

ModelSpec kink_spec(bool calibrate) {
  ModelSpec spec = testing::paper_spec(calibrate);
  spec.birth_kernel = testing::formula_spec("k0*a*(2-a)*(0.2 + abs(a - 1.37))", "birth_kernel");
  return spec;
}

TEST(KinkKernel, EquilibriumDilutionAgreesWithAQuadratureSplitAtTheKink) {
  const AgeModel model = build_model(kink_spec(false));  // k0 = 2
  const auto residual = [](double d) { return lotka_sharpe(2.0, d) - 1; };
  std::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      residual, 0.0, 5.0, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double expected = 0.5 * (lo + hi);
  EXPECT_NEAR(Equilibrium::compute(model).dilution(), expected, 1e-10);
  // The kink is a panel boundary: the breakpoints of the model hold it to 1e-12.
  const std::vector<double> b = breakpoints(model);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0], kKink, 1e-12);
}

TEST(KinkKernel, CalibratedConstantAgreesWithAQuadratureSplitAtTheKink) {
  const AgeModel model = build_model(kink_spec(true));  // D* = 1
  // k0 = 1 / int a (2 - a) (0.2 + |a - 1.37|) e^{-(1 + mu) a} da
  const double expected = 1 / lotka_sharpe(1.0, 1.0);
  EXPECT_NEAR(model.constants.at("k0"), expected, 1e-10 * expected);
}

// int P(a) e^{-r a} da = -e^{-r a} sum_j P^(j)(a) / r^(j+1) for a cubic P (coefficients c[0..3]).
double antiderivative(const double (&c)[4], double r, double a) {
  double p[4] = {c[0], c[1], c[2], c[3]}, sum = 0, rj = r;
  for (int j = 0; j < 4; ++j, rj *= r) {
    sum += (p[0] + a * (p[1] + a * (p[2] + a * p[3]))) / rj;
    for (int k = 0; k < 3; ++k) p[k] = (k + 1) * p[k + 1];  // P' in place
    p[3] = 0;
  }
  return -std::exp(-r * a) * sum;
}

// int_a^2 k~ in closed form, k~ = k0 a (2 - a) (0.2 + |a - 1.37|) e^{-r a}: the cubic
// k0 a (2 - a) (1.57 - a) left of the kink, k0 a (2 - a) (a - 1.17) right of it.
double closed_form_tail(double k0, double r, double a) {
  const double left[4] = {0, 3.14 * k0, -3.57 * k0, k0};
  const double right[4] = {0, -2.34 * k0, 3.17 * k0, -k0};
  if (a >= kKink) return antiderivative(right, r, 2) - antiderivative(right, r, a);
  return antiderivative(left, r, kKink) - antiderivative(left, r, a) + antiderivative(right, r, 2) -
         antiderivative(right, r, kKink);
}

// The sign changes of h on [0, 2], bracketed on a grid of 400 cells and solved.
template <class F>
std::vector<double> sign_changes_on_grid(F h) {
  std::vector<double> roots;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * i / n, b = 2.0 * (i + 1) / n;
    if ((h(a) < 0) != (h(b) < 0)) {
      std::uintmax_t it = 100;
      const auto [r0, r1] = boost::math::tools::toms748_solve(
          h, a, b, boost::math::tools::eps_tolerance<double>(50), it);
      roots.push_back(0.5 * (r0 + r1));
    }
  }
  return roots;
}

TEST(KinkKernel, B3IntegralAgreesWithAQuadratureSplitAtTheKinkAndTheSignChanges) {
  const Equilibrium eq = Equilibrium::compute(build_model(kink_spec(true)));
  const double d = eq.dilution(), k0 = eq.model().constants.at("k0"), r = d + kMu;
  const auto kt = [&](double a) { return kernel(k0, a) * std::exp(-r * a); };
  const auto tail = [&](double a) { return closed_form_tail(k0, r, a); };
  const double mean = integral([&](double s) { return s * kt(s); }, 0, 2);
  ASSERT_NEAR(tail(0), integral(kt, 0, 2), 1e-13);  // the closed form is right
  for (const double lambda : {0.8, 1.0, 1.3}) {
    const auto h = [&](double a) { return kt(a) - lambda * tail(a) / mean; };
    const std::vector<double> roots = sign_changes_on_grid(h);
    for (const double sigma : {0.0, 0.4}) {
      const double expected =
          integral([&](double a) { return std::exp(sigma * a) * std::abs(h(a)); }, 0, 2, roots);
      EXPECT_NEAR(b3_integral(eq, lambda, sigma), expected, 1e-10)
          << "lambda " << lambda << " sigma " << sigma;
    }
  }
}

// The Riemann enclosure of the weighted B3 integral contains the quadrature
// split at the kink and at the sign changes (closed-form tail), and is narrow.
TEST(KinkKernel, B3EnclosureContainsTheQuadratureSplitAtTheKink) {
  const Equilibrium eq = Equilibrium::compute(build_model(kink_spec(true)));
  const double d = eq.dilution(), k0 = eq.model().constants.at("k0"), r = d + kMu;
  const auto kt = [&](double a) { return kernel(k0, a) * std::exp(-r * a); };
  const auto tail = [&](double a) { return closed_form_tail(k0, r, a); };
  const double mean = integral([&](double s) { return s * kt(s); }, 0, 2);
  for (const double lambda : {0.8, 1.3}) {
    const auto h = [&](double a) { return kt(a) - lambda * tail(a) / mean; };
    const std::vector<double> roots = sign_changes_on_grid(h);
    for (const double sigma : {0.0, 0.4}) {
      const double expected =
          integral([&](double a) { return std::exp(sigma * a) * std::abs(h(a)); }, 0, 2, roots);
      B3EnclosureOptions options;
      options.width = 1e-2;
      const B3Enclosure e = enclose_b3_integral(eq, sigma, lambda, options);
      ASSERT_TRUE(e.proven);
      EXPECT_LE(e.integral.lo, expected) << "lambda " << lambda << " sigma " << sigma;
      EXPECT_GE(e.integral.hi, expected) << "lambda " << lambda << " sigma " << sigma;
      EXPECT_LE(e.integral.hi - e.integral.lo, 1e-2);
      EXPECT_GE(e.error_bound(b3_integral(eq, lambda, sigma)),
                0.5 * (e.integral.hi - e.integral.lo));
    }
  }
}

// Within 1e-7 of the B3 boundary the enclosure cannot show the integral < 1:
// its upper end exceeds 1 (the certificate then refuses that sigma).
TEST(KinkKernel, B3EnclosureNearOneDoesNotProveItBelowOne) {
  const Equilibrium eq = Equilibrium::compute(build_model(kink_spec(true)));
  const B3Check b3 = check_b3(eq);
  ASSERT_TRUE(b3.ok);
  const double sigma = b3.sigma_max - 1e-7;
  const B3Minimum m = minimise_b3(eq, sigma);
  ASSERT_LT(m.value, 1.0);
  ASSERT_GT(m.value, 1.0 - 1e-6);
  const B3Enclosure e = enclose_b3_integral(eq, sigma, m.lambda);
  ASSERT_TRUE(e.proven);
  EXPECT_GT(e.integral.hi, 1.0);
  EXPECT_GT(m.value + e.error_bound(m.value), 1.0);
  // Far from the boundary (half of sigma_max) it does show it.
  const B3Minimum half = minimise_b3(eq, 0.5 * b3.sigma_max);
  B3EnclosureOptions options;
  options.width = 0.5 * (1 - half.value);
  const B3Enclosure below = enclose_b3_integral(eq, 0.5 * b3.sigma_max, half.lambda, options);
  EXPECT_LT(half.value + below.error_bound(half.value), 1.0);
}

TEST(JumpKernel, IsRefusedNamingTheFieldAndTheAge) {
  ModelSpec spec = testing::paper_spec(true);
  spec.birth_kernel = testing::formula_spec("k0*a*(a < 1.43)", "birth_kernel");
  const InputError e = testing::input_error([&] { build_model(spec); });
  EXPECT_EQ(e.field(), "birth_kernel");
  EXPECT_EQ(e.value(), "\"k0*a*(a < 1.43)\"");
  EXPECT_EQ(e.rule(), "jumps at a = 1.43; A1 needs k continuous on [0, A] = [0, 2]");
  // A kink is not a jump: the same kernel made continuous is accepted.
  spec.birth_kernel = testing::formula_spec("k0*a*min(a, 1.43)", "birth_kernel");
  EXPECT_NO_THROW(build_model(spec));
}

}  // namespace
}  // namespace yieldtrack
