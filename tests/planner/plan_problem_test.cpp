// The planning NLP's exact derivatives against central finite differences
// (independent of Ipopt's checker), and the integrands' partial derivatives.
#include <gtest/gtest.h>

#include <random>

#include "planner/plan_integrands.h"
#include <yieldtrack/planner/plan_problem.h>

namespace yieldtrack {
namespace {

PlanProblem make_problem(PlanObjectiveType type, bool periodic) {
  PlanProblemSpec spec;
  spec.objective = type;
  spec.slew = 0.8;
  spec.smoothness = 0.03;
  spec.log_lower = -1.0, spec.log_upper = 1.5;
  spec.weight = AgeFunction::formula("1+0.5*cos(t)", {}, "w", "t");
  spec.demand = AgeFunction::formula("1.5+sin(t)", {}, "d", "t");
  if (!periodic) spec.log_ends = std::make_pair(0.0, std::log(3.0));
  const double end = type == PlanObjectiveType::kMinTime ? 1.0 : 3.0;
  return PlanProblem(
      periodic ? BsplineBasis::periodic(3, 7, end) : BsplineBasis::clamped(5, 4, end), spec);
}

Eigen::VectorXd random_point(const PlanProblem& problem, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.5, 1.0);
  Eigen::VectorXd x(problem.num_variables());
  for (int i = 0; i < x.size(); ++i) x[i] = u(gen);
  if (problem.has_extra_variable()) x[problem.extra_index()] = 2.3;  // T or m
  return x;
}

class ProblemDerivatives : public ::testing::TestWithParam<std::tuple<PlanObjectiveType, bool>> {};

TEST_P(ProblemDerivatives, MatchCentralDifferences) {
  auto [type, periodic] = GetParam();
  const PlanProblem problem = make_problem(type, periodic);
  const Eigen::VectorXd x = random_point(problem, 7);
  const int n = problem.num_variables(), m = problem.num_constraints();
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(m, -1.0, 2.0);
  const double h = 1e-6, sigma = 0.7;
  const Eigen::VectorXd g = problem.gradient(x);
  const Eigen::MatrixXd hess = problem.lagrangian_hessian(x, sigma, lambda);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n);
  const Eigen::VectorXd values = problem.jacobian_values(x);
  for (Eigen::Index k = 0; k < values.size(); ++k)
    jac(problem.jacobian_pattern()[k].first, problem.jacobian_pattern()[k].second) += values[k];
  auto lagrangian_gradient = [&](const Eigen::VectorXd& y) {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(m, n);
    const Eigen::VectorXd v = problem.jacobian_values(y);
    for (Eigen::Index k = 0; k < v.size(); ++k)
      j(problem.jacobian_pattern()[k].first, problem.jacobian_pattern()[k].second) += v[k];
    return Eigen::VectorXd(sigma * problem.gradient(y) + j.transpose() * lambda);
  };
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd up = x, down = x;
    up[i] += h, down[i] -= h;
    const double fd = (problem.objective(up) - problem.objective(down)) / (2 * h);
    EXPECT_NEAR(g[i], fd, 1e-6 * (1 + std::abs(fd))) << i;
    const Eigen::VectorXd dg = (problem.constraints(up) - problem.constraints(down)) / (2 * h);
    EXPECT_LT((jac.col(i) - dg).cwiseAbs().maxCoeff(), 1e-6) << i;
    const Eigen::VectorXd dl = (lagrangian_gradient(up) - lagrangian_gradient(down)) / (2 * h);
    EXPECT_LT((hess.col(i) - dl).cwiseAbs().maxCoeff(), 1e-5 * (1 + dl.cwiseAbs().maxCoeff())) << i;
  }
  EXPECT_LT((hess - hess.transpose()).cwiseAbs().maxCoeff(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllObjectives, ProblemDerivatives,
                         ::testing::Values(std::make_tuple(PlanObjectiveType::kYield, true),
                                           std::make_tuple(PlanObjectiveType::kHarvest, true),
                                           std::make_tuple(PlanObjectiveType::kDemand, true),
                                           std::make_tuple(PlanObjectiveType::kHarvest, false),
                                           std::make_tuple(PlanObjectiveType::kMargin, false),
                                           std::make_tuple(PlanObjectiveType::kMinTime, false)));

TEST(PlanProblem, SmoothnessTermIsTheExactIntegralOfTheSquaredCurvature) {
  // v = a t^2 on a clamped cubic spline (exactly representable): int_0^T (2a)^2 = 4 a^2 T.
  PlanProblemSpec spec;
  spec.objective = PlanObjectiveType::kMargin;
  spec.smoothness = 1.0;
  spec.log_lower = -100, spec.log_upper = 100;
  const BsplineBasis basis = BsplineBasis::clamped(3, 5, 2.0);
  // Coefficients of t^2 by interpolation at Greville-like points (exact for polynomials).
  const int p = basis.num_parameters();
  Eigen::MatrixXd a(p, p);
  Eigen::VectorXd b(p);
  for (int i = 0; i < p; ++i) {
    const double t = 2.0 * i / (p - 1);
    a.row(i) = basis.basis_values(t).transpose();
    b[i] = 0.3 * t * t;
  }
  Eigen::VectorXd x(p + 1);
  x.head(p) = a.fullPivLu().solve(b);
  x[p] = 0.0;
  const PlanProblem problem(basis, spec);
  EXPECT_NEAR(problem.objective(x), 4 * 0.09 * 2.0, 1e-11);
}

}  // namespace
}  // namespace yieldtrack
