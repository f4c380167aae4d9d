// Lemma 2 (lem:J(e)): P, P~, beta1, beta2 and the maximisation over (p1, p2).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <yieldtrack/tracker/observer_certificate.h>

namespace yieldtrack {
namespace {

TEST(CertificateObserver, LyapunovIdentityHoldsExactly) {
  // L^T P + P L = -P~ for the paper's P~ (checked for random gains and p).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> draw(0.1, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    double l1 = draw(rng), l2 = draw(rng), p1 = draw(rng) / 5, p2 = draw(rng) / 5;
    ObserverAnalysis a = analyse_observer(l1, l2, p1, p2);
    Eigen::Matrix2d L = observer_matrix(l1, l2);
    Eigen::Matrix2d lhs = L.transpose() * a.P + a.P * L;
    EXPECT_LT((lhs + a.P_tilde).norm(), 1e-12 * (1 + a.P_tilde.norm()));
  }
}

TEST(CertificateObserver, Beta2IsTheYoungConstant) {
  // beta2 = |l^T (P + P^T)|^2 / (2 K~1), computed here from the matrices.
  ObserverAnalysis a = analyse_observer(4, 8, 0.7, 0.3);
  Eigen::Vector2d l(4, 8);
  double expected = (l.transpose() * (a.P + a.P.transpose())).squaredNorm() / (2 * a.K1_tilde);
  EXPECT_NEAR(a.beta2, expected, 1e-12 * expected);
}

TEST(CertificateObserver, FeasibilityMatchesPositiveDefiniteness) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> draw(0.01, 3.0);
  int feasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    double p1 = draw(rng), p2 = draw(rng);
    ObserverAnalysis a = analyse_observer(4, 8, p1, p2);
    bool definite = a.K1 > 0 && a.K1_tilde > 0;
    EXPECT_EQ(a.feasible, definite) << p1 << " " << p2;
    feasible += a.feasible;
  }
  EXPECT_GT(feasible, 0);
}

TEST(CertificateObserver, PaperGainsOptimum) {
  ObserverOptimum opt = optimise_observer(4, 8);
  ASSERT_TRUE(opt.feasible) << opt.message;
  EXPECT_NEAR(opt.best.beta1, 0.1814, 5e-4);
  EXPECT_NEAR(opt.best.p1, 0.889, 5e-3);
  EXPECT_NEAR(opt.best.p2, 0.347, 5e-3);
  // No feasible point of a fine brute-force grid beats the optimiser.
  double grid_best = 0;
  for (int i = 1; i < 400; ++i) {
    for (int j = 1; j < 400; ++j) {
      ObserverAnalysis a = analyse_observer(4, 8, i * 1.0 / 400, j * 1.0 / 400);
      if (a.feasible) grid_best = std::max(grid_best, a.beta1);
    }
  }
  EXPECT_GE(opt.best.beta1, grid_best - 1e-9);
  EXPECT_LT(opt.best.beta1 - grid_best, 1e-3);
}

// The point where P~ = p1 I is proven optimal for gains over six decades,
// and the numerical search (grid and COBYLA, a second method) never finds a
// larger beta1; it stops within 1 % of it (within 1e-6 at the paper's gains,
// where the kinks are milder). At l1 = 1000, l2 = 0.001 the test matrix U is
// singular to rounding (smallest eigenvalue 1e-15): optimality is not
// proven there and optimise_observer searches.
TEST(CertificateObserver, ScalarPointIsTheOptimumTheSearchFinds) {
  ObserverOptimisationOptions search_only;
  search_only.scalar_point = false;
  for (double l1 : {1e-3, 0.1, 0.5, 4.0, 20.0, 1e3}) {
    for (double l2 : {1e-3, 0.5, 8.0, 50.0, 1e3}) {
      const ObserverOptimum proven = optimise_observer(l1, l2);
      const ObserverOptimum searched = optimise_observer(l1, l2, search_only);
      ASSERT_TRUE(proven.feasible && searched.feasible) << l1 << " " << l2;
      EXPECT_FALSE(searched.proven_optimal);
      if (l1 == 1e3 && l2 == 1e-3) continue;
      EXPECT_TRUE(proven.proven_optimal) << l1 << " " << l2;
      EXPECT_EQ(proven.evaluations, 1);
      EXPECT_NEAR(proven.best.p1, 2 * l1 / (1 + l2), 1e-15 * proven.best.p1);
      EXPECT_NEAR(proven.best.P_tilde(0, 1), 0.0, 1e-12 * proven.best.P_tilde.norm());
      EXPECT_LE(searched.best.beta1, proven.best.beta1 * (1 + 1e-12)) << l1 << " " << l2;
      EXPECT_GT(searched.best.beta1, 0.99 * proven.best.beta1) << l1 << " " << l2;
    }
  }
  const ObserverOptimum paper = optimise_observer(4, 8),
                        paper_searched = optimise_observer(4, 8, search_only);
  EXPECT_NEAR(paper_searched.best.beta1, paper.best.beta1, 1e-6 * paper.best.beta1);
}

TEST(CertificateObserver, DerivativeOfJSatisfiesLemma) {
  // Along e' = L e + l delta with an arbitrary delta(t), dJ/dt (exact, from
  // the ODE) stays below -2 beta1 J + beta2 delta^2 at every sample.
  ObserverOptimum opt = optimise_observer(4, 8);
  ASSERT_TRUE(opt.feasible);
  const ObserverAnalysis& a = opt.best;
  Eigen::Matrix2d L = observer_matrix(4, 8);
  Eigen::Vector2d l(4, 8);
  std::mt19937 rng(3);
  std::normal_distribution<double> draw(0.0, 1.0);
  double worst = -1e300;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Vector2d e(draw(rng), draw(rng));
    double delta = draw(rng) * (trial % 3);
    double dJ = 2 * e.dot(a.P * (L * e + l * delta));
    double bound = -2 * a.beta1 * e.dot(a.P * e) + a.beta2 * delta * delta;
    worst = std::max(worst, dJ - bound);
  }
  EXPECT_LE(worst, 1e-10);
}

TEST(CertificateObserver, NonPositiveGainsAreInfeasible) {
  EXPECT_FALSE(optimise_observer(4, 0).feasible);
  EXPECT_FALSE(optimise_observer(4, -1).feasible);
  EXPECT_FALSE(optimise_observer(-1, 8).feasible);
  EXPECT_FALSE(optimise_observer(-1, 8).message.empty());
  // And the inequality itself confirms it on a grid for l2 = 0.
  for (int i = 1; i < 50; ++i) {
    for (int j = 1; j < 50; ++j) EXPECT_FALSE(analyse_observer(4, 0, i * 0.1, j * 0.1).feasible);
  }
}

TEST(CertificateObserver, OptimumScalesWithGains) {
  // Large gains are still feasible and give a positive beta1.
  for (double l1 : {0.5, 2.0, 20.0}) {
    for (double l2 : {0.5, 8.0, 50.0}) {
      ObserverOptimum opt = optimise_observer(l1, l2);
      ASSERT_TRUE(opt.feasible) << l1 << " " << l2;
      EXPECT_GT(opt.best.beta1, 0);
      EXPECT_TRUE(opt.best.feasible);
    }
  }
}

}  // namespace
}  // namespace yieldtrack
