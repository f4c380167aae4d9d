// Ceres Solver behind the fit (identify/least_squares.h).
#include "identify/least_squares.h"

#include <ceres/ceres.h>

#include <cmath>
#include <memory>

namespace yieldtrack::identify_detail {
namespace {

// All residuals and the Jacobian at Ceres's current point, computed once
// before Ceres asks the residual blocks for theirs.
class SharedResiduals : public ceres::EvaluationCallback {
 public:
  SharedResiduals(const LeastSquaresProblem& problem, const std::vector<double>& u,
                  const std::vector<bool>& free)
      : problem_(problem), u_(u), free_(free) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (!new_evaluation_point && (!evaluate_jacobians || has_jacobian_)) return;
    const int p = static_cast<int>(u_.size());
    Eigen::VectorXd theta(p);
    for (int j = 0; j < p; ++j) theta[j] = problem_.scale[j] * u_[j];
    ok_ = problem_.residuals(theta, residuals_, evaluate_jacobians ? &jacobian_ : nullptr, free_);
    ok_ = ok_ && residuals_.size() == problem_.residual_count && residuals_.allFinite();
    has_jacobian_ = ok_ && evaluate_jacobians;
  }

  bool ok() const { return ok_; }
  double residual(int i) const { return residuals_[i]; }
  // d r_i / d u_j = d r_i / d theta_j * s_j
  double derivative(int i, int j) const { return jacobian_(i, j) * problem_.scale[j]; }

 private:
  const LeastSquaresProblem& problem_;
  const std::vector<double>& u_;
  const std::vector<bool>& free_;
  Eigen::VectorXd residuals_;
  Eigen::MatrixXd jacobian_;
  bool ok_ = false, has_jacobian_ = false;
};

// Residual i: one residual, one parameter block of size 1 per parameter.
class SampleResidual : public ceres::CostFunction {
 public:
  SampleResidual(const SharedResiduals& shared, int index, int parameters)
      : shared_(shared), index_(index) {
    set_num_residuals(1);
    for (int j = 0; j < parameters; ++j) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** jacobians) const override {
    if (!shared_.ok()) return false;
    residuals[0] = shared_.residual(index_);
    if (jacobians != nullptr) {
      for (std::size_t j = 0; j < parameter_block_sizes().size(); ++j)
        if (jacobians[j] != nullptr)
          jacobians[j][0] = shared_.derivative(index_, static_cast<int>(j));
    }
    return true;
  }

 private:
  const SharedResiduals& shared_;
  int index_;
};

ceres::LossFunction* make_loss(const RobustLoss& loss) {
  if (loss.type == "huber") return new ceres::HuberLoss(loss.scale);
  if (loss.type == "cauchy") return new ceres::CauchyLoss(loss.scale);
  if (loss.type == "soft_l1") return new ceres::SoftLOneLoss(loss.scale);
  return nullptr;
}

// The problem over u = theta / s: its blocks are the entries of `u`.
struct CeresProblem {
  std::vector<double> u;
  std::unique_ptr<SharedResiduals> shared;
  std::unique_ptr<ceres::Problem> problem;
};

void build(CeresProblem& c, const LeastSquaresProblem& p, const Eigen::VectorXd& start,
           const std::vector<bool>& free, bool bounded) {
  const int n = static_cast<int>(start.size());
  c.u.resize(n);
  for (int j = 0; j < n; ++j) c.u[j] = std::clamp(start[j], p.lower[j], p.upper[j]) / p.scale[j];
  c.shared = std::make_unique<SharedResiduals>(p, c.u, free);
  ceres::Problem::Options options;
  options.evaluation_callback = c.shared.get();
  c.problem = std::make_unique<ceres::Problem>(options);
  std::vector<double*> blocks;
  for (double& value : c.u) blocks.push_back(&value);
  ceres::LossFunction* loss = make_loss(p.loss);  // owned by the problem, shared by the blocks
  for (int i = 0; i < p.residual_count; ++i)
    c.problem->AddResidualBlock(new SampleResidual(*c.shared, i, n), loss, blocks);
  for (int j = 0; j < n; ++j) {
    if (bounded) {
      c.problem->SetParameterLowerBound(&c.u[j], 0, p.lower[j] / p.scale[j]);
      c.problem->SetParameterUpperBound(&c.u[j], 0, p.upper[j] / p.scale[j]);
    }
    if (!free[j]) c.problem->SetParameterBlockConstant(&c.u[j]);
  }
}

Eigen::VectorXd theta_of(const CeresProblem& c, const LeastSquaresProblem& p) {
  Eigen::VectorXd theta(static_cast<Eigen::Index>(c.u.size()));
  for (std::size_t j = 0; j < c.u.size(); ++j) theta[j] = c.u[j] * p.scale[j];
  return theta;
}

// The cost of theta with the problem's loss, and the plain sum of squares.
bool evaluate_cost(const LeastSquaresProblem& p, const Eigen::VectorXd& theta,
                   const std::vector<bool>& free, LeastSquaresResult& out) {
  Eigen::VectorXd r;
  if (!p.residuals(theta, r, nullptr, free) || !r.allFinite()) return false;
  out.sum_of_squares = r.squaredNorm();
  std::unique_ptr<ceres::LossFunction> loss(make_loss(p.loss));
  out.cost = 0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    double rho[3] = {r[i] * r[i], 1, 0};
    if (loss) loss->Evaluate(r[i] * r[i], rho);
    out.cost += 0.5 * rho[0];
  }
  return true;
}

}  // namespace

LeastSquaresResult minimise(const LeastSquaresProblem& p, const Eigen::VectorXd& start,
                            const std::vector<bool>& free) {
  LeastSquaresResult out;
  CeresProblem c;
  build(c, p, start, free, true);
  const bool any_free = std::find(free.begin(), free.end(), true) != free.end();
  if (any_free) {
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options.max_num_iterations = p.max_iterations;
    options.function_tolerance = 1e-12;
    options.gradient_tolerance = 1e-12;
    options.parameter_tolerance = 1e-10;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, c.problem.get(), &summary);
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    out.termination = summary.message;
  } else {
    out.converged = true;
    out.termination = "no free parameter";
  }
  out.theta = theta_of(c, p);
  out.usable = evaluate_cost(p, out.theta, free, out);
  return out;
}

JacobianCovariance jacobian_covariance(const LeastSquaresProblem& p, const Eigen::VectorXd& theta) {
  const int n = static_cast<int>(theta.size());
  const std::vector<bool> free(n, true);
  JacobianCovariance out;
  out.matrix = Eigen::MatrixXd::Constant(n, n, std::nan(""));
  Eigen::VectorXd r;
  Eigen::MatrixXd jacobian;
  if (!p.residuals(theta, r, &jacobian, free)) return out;
  const Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(p.scale.data(), n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian * s.asDiagonal(), Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  std::vector<int> dropped;
  for (int k = 0; k < sigma.size(); ++k) {
    if (sigma[k] > sigma[0] * 1e-7 && sigma[k] > 0)
      ++out.rank;
    else
      dropped.push_back(k);
  }
  out.null_space.resize(n, static_cast<Eigen::Index>(dropped.size()));
  for (std::size_t k = 0; k < dropped.size(); ++k)
    out.null_space.col(k) = svd.matrixV().col(dropped[k]);

  CeresProblem c;
  build(c, p, theta, free, false);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = -1;  // drop the terms of eigenvalue ratio < 1e-14
  options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(options);
  std::vector<const double*> blocks;
  for (const double& value : c.u) blocks.push_back(&value);
  if (!covariance.Compute(blocks, c.problem.get())) return out;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) {
      double value = 0;
      covariance.GetCovarianceBlock(&c.u[j], &c.u[k], &value);
      out.matrix(j, k) = value * p.scale[j] * p.scale[k];
    }
  out.computed = true;
  return out;
}

}  // namespace yieldtrack::identify_detail
