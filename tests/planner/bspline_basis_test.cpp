// B-spline basis identities, checked against an independent recursive
// Cox-de Boor evaluation and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <yieldtrack/model/bspline_basis.h>
#include <yieldtrack/model/bspline_reference.h>

namespace yieldtrack {
namespace {

// The textbook recursion B_{i,0} = 1 on [t_i, t_{i+1}), B_{i,k} = ... (0/0 = 0).
double cox_de_boor(const Eigen::VectorXd& t, int i, int k, double x) {
  if (k == 0) return (t[i] <= x && x < t[i + 1]) ? 1.0 : 0.0;
  double value = 0.0;
  if (t[i + k] > t[i]) value += (x - t[i]) / (t[i + k] - t[i]) * cox_de_boor(t, i, k - 1, x);
  if (t[i + k + 1] > t[i + 1])
    value += (t[i + k + 1] - x) / (t[i + k + 1] - t[i + 1]) * cox_de_boor(t, i + 1, k - 1, x);
  return value;
}

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(gen);
  return v;
}

class BasisTest : public ::testing::TestWithParam<std::tuple<bool, int>> {
 protected:
  BsplineBasis make() const {
    auto [periodic, degree] = GetParam();
    return periodic ? BsplineBasis::periodic(degree, 7, 2.5)
                    : BsplineBasis::clamped(degree, 7, 2.5);
  }
};

TEST_P(BasisTest, PartitionOfUnityAndAgreementWithRecursiveDefinition) {
  const BsplineBasis basis = make();
  const Eigen::VectorXd p = random_vector(basis.num_parameters(), 3);
  const Eigen::VectorXd c = basis.expansion() * p;
  for (double t = 0.0; t < 2.5; t += 0.0137) {
    EXPECT_NEAR(basis.basis_values(t).sum(), 1.0, 1e-13) << t;
    double naive = 0.0;
    for (int i = 0; i < basis.num_basis(); ++i)
      naive += c[i] * cox_de_boor(basis.knots(), i, basis.degree(), t);
    EXPECT_NEAR(basis.evaluate(p, t), naive, 1e-12) << t;
  }
}

TEST_P(BasisTest, DerivativesMatchFiniteDifferences) {
  const BsplineBasis basis = make();
  const Eigen::VectorXd p = random_vector(basis.num_parameters(), 5);
  const double h = 1e-5;
  for (double t = 0.05; t < 2.45; t += 0.0731) {
    const double fd1 = (basis.evaluate(p, t + h) - basis.evaluate(p, t - h)) / (2 * h);
    EXPECT_NEAR(basis.evaluate(p, t, 1), fd1, 1e-7) << t;
    const double fd2 = (basis.evaluate(p, t + h, 1) - basis.evaluate(p, t - h, 1)) / (2 * h);
    EXPECT_NEAR(basis.evaluate(p, t, 2), fd2, 1e-6) << t;
  }
}

TEST_P(BasisTest, ConvexHullBoundContainsExactRangeWhichContainsSamples) {
  const BsplineBasis basis = make();
  for (unsigned seed = 1; seed < 6; ++seed) {
    const BsplineLogReference ref(basis, random_vector(basis.num_parameters(), seed));
    const auto [hull_lo, hull_hi] = ref.convex_hull_log_derivative_range();
    const auto [lo, hi] = *ref.exact_log_derivative_range();
    double sample_lo = basis.is_periodic() ? INFINITY : 0.0;
    double sample_hi = basis.is_periodic() ? -INFINITY : 0.0;
    for (int i = 0; i <= 200000; ++i) {
      const double d = ref.log_derivative(2.5 * i / 200000);
      sample_lo = std::min(sample_lo, d), sample_hi = std::max(sample_hi, d);
    }
    EXPECT_LE(hull_lo, lo + 1e-14);
    EXPECT_GE(hull_hi, hi - 1e-14);
    EXPECT_LE(lo, sample_lo + 1e-11 * std::abs(sample_lo));
    EXPECT_GE(hi, sample_hi - 1e-11 * std::abs(sample_hi));
    EXPECT_NEAR(lo, sample_lo, 1e-6);  // dense sampling converges to the exact extrema
    EXPECT_NEAR(hi, sample_hi, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(ClampedAndPeriodic, BasisTest,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(3, 5)));

TEST(BsplineBasis, DerivativeMapIsTheScaledDifferenceFormula) {
  const BsplineBasis basis = BsplineBasis::clamped(3, 5, 2.0);
  const Eigen::VectorXd c = random_vector(basis.num_parameters(), 9);
  const Eigen::VectorXd d = basis.derivative_map(1) * c;
  const Eigen::VectorXd& t = basis.knots();
  ASSERT_EQ(d.size(), c.size() - 1);
  for (int i = 1; i < c.size(); ++i)
    EXPECT_NEAR(d[i - 1], 3 * (c[i] - c[i - 1]) / (t[i + 3] - t[i]), 1e-14);
  EXPECT_NEAR(basis.evaluate(c, 0.0), c[0], 1e-14);  // clamped ends interpolate
  EXPECT_NEAR(basis.evaluate(c, 2.0), c[c.size() - 1], 1e-14);
  EXPECT_NEAR(basis.evaluate(c, 0.0, 1), d[0], 1e-12);
}

TEST(BsplineBasis, PeriodicSplineIsSmoothAcrossThePeriod) {
  const BsplineBasis basis = BsplineBasis::periodic(5, 6, 3.0);
  const Eigen::VectorXd p = random_vector(6, 11);
  for (int r = 0; r <= 4; ++r) {
    EXPECT_NEAR(basis.evaluate(p, 3.0 - 1e-9, r), basis.evaluate(p, 1e-9, r), 1e-5) << r;
    EXPECT_NEAR(basis.evaluate(p, 0.7 + 3.0, r), basis.evaluate(p, 0.7, r), 1e-11) << r;
  }
  // The last k de Boor coefficients repeat the first k (scipy's periodic form).
  const Eigen::VectorXd c = basis.expansion() * p;
  ASSERT_EQ(c.size(), 11);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(c[j + 6], c[j]);
}

TEST(BsplineLogReference, ValueDerivativeAndTails) {
  const BsplineBasis basis = BsplineBasis::clamped(3, 4, 2.0);
  const Eigen::VectorXd p = random_vector(basis.num_parameters(), 2);
  const BsplineLogReference ref(basis, p);
  const Eigen::VectorXd c = basis.expansion() * p;
  for (double t : {0.3, 1.1, 1.9}) {
    double v = 0.0;  // ln y_ref by the textbook recursion
    for (int i = 0; i < basis.num_basis(); ++i)
      v += c[i] * cox_de_boor(basis.knots(), i, basis.degree(), t);
    EXPECT_NEAR(ref.value(t), std::exp(v), 1e-13 * std::exp(v));
    // Against central differences of the value and of its logarithm (step
    // 1e-4: truncation ~1e-8 times the third derivative, far below 1e-6).
    const double h = 1e-4;
    EXPECT_NEAR(ref.derivative(t), (ref.value(t + h) - ref.value(t - h)) / (2 * h),
                1e-6 * ref.value(t));
    EXPECT_NEAR(ref.log_derivative(t),
                (std::log(ref.value(t + h)) - std::log(ref.value(t - h))) / (2 * h), 1e-6);
  }
  EXPECT_EQ(ref.tail().kind, ReferenceTail::Kind::kConstantAfter);
  EXPECT_NEAR(ref.value(7.0), std::exp(p[p.size() - 1]), 1e-14);
  EXPECT_EQ(ref.log_derivative(7.0), 0.0);
  const BsplineLogReference periodic(BsplineBasis::periodic(3, 4, 2.0), random_vector(4, 3));
  EXPECT_EQ(periodic.tail().kind, ReferenceTail::Kind::kPeriodic);
  EXPECT_NEAR(periodic.value(0.4), periodic.value(6.4), 1e-13);
}

}  // namespace
}  // namespace yieldtrack
