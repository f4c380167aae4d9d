// Bunch-Kaufman LDL^T (planner/symmetric_ldlt.h) against independent facts:
// the inertia from Eigen's symmetric eigensolver, the inertia of a KKT matrix
// [H J^T; J 0] (H positive definite, J of full row rank m: exactly m negative
// eigenvalues), the residual of the solution, and exact singularity.
#include "planner/symmetric_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

namespace yieldtrack {
namespace {

Eigen::MatrixXd random_symmetric(int n, std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) a(i, j) = a(j, i) = normal(random);
  return a;
}

// ||A x - b|| relative to ||A|| ||x||, for a solution computed in place.
double relative_residual(const Eigen::MatrixXd& a, const SymmetricLdlt& ldlt,
                         std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(a.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = normal(random);
  Eigen::VectorXd x = b;
  ldlt.solve_in_place(x.data());
  return (a * x - b).lpNorm<Eigen::Infinity>() /
         (a.cwiseAbs().rowwise().sum().maxCoeff() * x.lpNorm<Eigen::Infinity>());
}

int negative_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((lambda.array() < 0).count());
}

TEST(SymmetricLdlt, InertiaAndSolutionOfRandomIndefiniteMatrices) {
  std::mt19937 random(7);
  for (int n : {1, 2, 3, 5, 8, 17, 40, 97}) {
    const Eigen::MatrixXd a = random_symmetric(n, random);
    SymmetricLdlt ldlt;
    ASSERT_TRUE(ldlt.factorise(a)) << "n = " << n;
    EXPECT_EQ(ldlt.negative_eigenvalues(), negative_eigenvalues(a)) << "n = " << n;
    EXPECT_LT(relative_residual(a, ldlt, random), 1e-14) << "n = " << n;
  }
}

// [H J^T; J 0] in the order Ipopt's augmented system has (x first, then the
// multipliers): the zero block forces 2x2 pivots and interchanges.
TEST(SymmetricLdlt, KktMatrixHasOneNegativeEigenvaluePerConstraint) {
  std::mt19937 random(11);
  for (auto [n, m] : {std::pair{1, 1}, {4, 2}, {17, 12}, {30, 29}}) {
    const Eigen::MatrixXd r = random_symmetric(n, random);
    const Eigen::MatrixXd h = r * r + Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd j = random_symmetric(std::max(n, m), random).topLeftCorner(m, n);
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
    kkt.topLeftCorner(n, n) = h;
    kkt.bottomLeftCorner(m, n) = j;
    kkt.topRightCorner(n, m) = j.transpose();
    SymmetricLdlt ldlt;
    ASSERT_TRUE(ldlt.factorise(kkt));
    EXPECT_EQ(ldlt.negative_eigenvalues(), m) << "n = " << n << ", m = " << m;
    EXPECT_LT(relative_residual(kkt, ldlt, random), 1e-14);
  }
}

TEST(SymmetricLdlt, TwoByTwoPivotOfAZeroDiagonal) {
  const Eigen::MatrixXd a{{0, 3}, {3, 0}};  // eigenvalues +3 and -3
  SymmetricLdlt ldlt;
  ASSERT_TRUE(ldlt.factorise(a));
  EXPECT_EQ(ldlt.negative_eigenvalues(), 1);
  double x[2] = {6, 3};  // A x = (6, 3): x = (1, 2)
  ldlt.solve_in_place(x);
  EXPECT_DOUBLE_EQ(x[0], 1);
  EXPECT_DOUBLE_EQ(x[1], 2);
}

TEST(SymmetricLdlt, OnlyTheLowerTriangleIsRead) {
  std::mt19937 random(3);
  const Eigen::MatrixXd a = random_symmetric(12, random);
  Eigen::MatrixXd lower = a.triangularView<Eigen::Lower>();
  lower.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
  SymmetricLdlt ldlt;
  ASSERT_TRUE(ldlt.factorise(lower));
  EXPECT_EQ(ldlt.negative_eigenvalues(), negative_eigenvalues(a));
  EXPECT_LT(relative_residual(a, ldlt, random), 1e-14);
}

TEST(SymmetricLdlt, ExactlySingularMatricesAreRefused) {
  Eigen::MatrixXd zero_column = Eigen::MatrixXd::Identity(3, 3);
  zero_column(1, 1) = 0;
  Eigen::MatrixXd rank_one(2, 2);
  rank_one << 1, 1, 1, 1;
  SymmetricLdlt ldlt;
  EXPECT_FALSE(ldlt.factorise(zero_column));
  EXPECT_FALSE(ldlt.factorise(rank_one));
  EXPECT_FALSE(ldlt.factorise(Eigen::MatrixXd::Zero(4, 4)));
  Eigen::MatrixXd with_nan = Eigen::MatrixXd::Identity(2, 2);
  with_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ldlt.factorise(with_nan));
}

}  // namespace
}  // namespace yieldtrack
