#include <cmath>
#include <limits>

#include "planner/plan_integrands.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/planner/plan_problem.h>

namespace yieldtrack {

namespace {

constexpr double kInfinity = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19)

bool integral_objective(PlanObjectiveType type) {
  return type == PlanObjectiveType::kYield || type == PlanObjectiveType::kHarvest ||
         type == PlanObjectiveType::kDemand;
}

}  // namespace

struct PlanProblem::Integrals {
  double value = 0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

PlanProblem::PlanProblem(BsplineBasis basis, PlanProblemSpec spec)
    : basis_(std::move(basis)), spec_(std::move(spec)) {
  p_ = basis_.num_parameters();
  const bool extra = spec_.objective == PlanObjectiveType::kMargin ||
                     spec_.objective == PlanObjectiveType::kMinTime;
  extra_ = extra ? p_ : -1;
  n_ = p_ + (extra ? 1 : 0);
  if (spec_.log_ends && basis_.is_periodic())
    throw NumericalError("plan problem: end conditions given for a periodic basis");
  if (spec_.log_ends && p_ < 6)
    throw NumericalError("plan problem: a clamped plan needs at least 6 coefficients");
  set_up_quadrature();
  set_up_bounds();
}

// Only what the objective uses is set up: the basis at the nodes for the
// integral objectives, S = int B2^T B2 when the smoothness weight is not 0
// (S = 0 otherwise, the term vanishes).
void PlanProblem::set_up_quadrature() {
  const bool integrals = integral_objective(spec_.objective), smooth = spec_.smoothness != 0.0;
  smoothing_ = Eigen::MatrixXd::Zero(p_, p_);
  if (!integrals && !smooth) return;
  const QuadratureRule rule =
      gauss_legendre_rule(0.0, basis_.domain_end(), basis_.intervals(), spec_.points_per_span);
  const int q = static_cast<int>(rule.nodes.size());
  node_weights_ = rule.weights;
  if (smooth) {
    Eigen::MatrixXd b2(q, p_);
    for (int i = 0; i < q; ++i) b2.row(i) = basis_.basis_values(rule.nodes[i], 2).transpose();
    smoothing_ = b2.transpose() * node_weights_.asDiagonal() * b2;
  }
  if (integrals) set_up_integrands(rule);
}

void PlanProblem::set_up_integrands(const QuadratureRule& rule) {
  const int q = static_cast<int>(rule.nodes.size());
  b0_.resize(q, p_), b1_.resize(q, p_);
  weight_at_nodes_.resize(q), demand_at_nodes_.resize(q);
  for (int i = 0; i < q; ++i) {
    const double t = rule.nodes[i];
    b0_.row(i) = basis_.basis_values(t, 0).transpose();
    b1_.row(i) = basis_.basis_values(t, 1).transpose();
    weight_at_nodes_[i] = spec_.weight(t);
    demand_at_nodes_[i] = spec_.objective == PlanObjectiveType::kDemand ? spec_.demand(t) : 0;
    if (!std::isfinite(weight_at_nodes_[i]) || !std::isfinite(demand_at_nodes_[i]))
      throw InputError(
          spec_.objective == PlanObjectiveType::kDemand ? "objective.demand" : "objective.weight",
          "t = " + format_number(t), "must be finite on the horizon");
  }
  // The rewards are time averages (1/T) int ...
  if (spec_.objective == PlanObjectiveType::kYield ||
      spec_.objective == PlanObjectiveType::kHarvest)
    weight_at_nodes_ /= basis_.domain_end();
}

void PlanProblem::add_rows(const Eigen::SparseMatrix<double>& map, double extra_coefficient,
                           double lower, double upper, double quadratic) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = map;
  for (int r = 0; r < rows.rows(); ++r) {
    bool free = extra_coefficient != 0.0 || quadratic != 0.0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, r); it; ++it)
      free = free || x_lower_[it.col()] < x_upper_[it.col()];
    if (!free) continue;  // fixed end coefficients: the row is 0, inside every bound
    const int row = static_cast<int>(row_lower_.size());
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, r); it; ++it)
      entries_.emplace_back(row, static_cast<int>(it.col()), it.value());
    if (extra_coefficient != 0.0) entries_.emplace_back(row, extra_, extra_coefficient);
    if (quadratic != 0.0) quadratic_rows_.emplace_back(row, quadratic);
    row_lower_.conservativeResize(row + 1), row_upper_.conservativeResize(row + 1);
    row_lower_[row] = lower, row_upper_[row] = upper;
  }
}

void PlanProblem::set_up_bounds() {
  x_lower_ = Eigen::VectorXd::Constant(n_, spec_.log_lower);
  x_upper_ = Eigen::VectorXd::Constant(n_, spec_.log_upper);
  start_ = Eigen::VectorXd::Zero(n_);
  if (spec_.start.size() == p_)
    start_.head(p_) = spec_.start.cwiseMax(spec_.log_lower).cwiseMin(spec_.log_upper);
  else
    start_.head(p_).setConstant(0.5 * (spec_.log_lower + spec_.log_upper));
  if (spec_.log_ends) {
    for (int i = 0; i < 3; ++i) {
      x_lower_[i] = x_upper_[i] = start_[i] = spec_.log_ends->first;
      x_lower_[p_ - 1 - i] = x_upper_[p_ - 1 - i] = start_[p_ - 1 - i] = spec_.log_ends->second;
    }
  }
  const double lo = spec_.slope_lower, hi = spec_.slope_upper;
  const Eigen::SparseMatrix<double> d1 = basis_.derivative_map(1);
  switch (spec_.objective) {
    case PlanObjectiveType::kMargin:
      x_lower_[extra_] = -kInfinity, x_upper_[extra_] = kInfinity;
      start_[extra_] = spec_.start_extra;
      add_rows(d1, -1.0, lo, kInfinity);
      add_rows(d1, 1.0, -kInfinity, hi);
      break;
    case PlanObjectiveType::kMinTime: {
      // |v(T) - v(0)| <= T max|v'| bounds T below.
      const double jump =
          spec_.log_ends ? std::abs(spec_.log_ends->second - spec_.log_ends->first) : 0.0;
      x_lower_[extra_] = std::max(1e-6, jump / std::max(hi, -lo));
      x_upper_[extra_] = kInfinity;
      start_[extra_] = std::max(spec_.start_extra, 1.5 * x_lower_[extra_]);
      add_rows(d1, -lo, 0.0, kInfinity);
      add_rows(d1, -hi, -kInfinity, 0.0);
      break;
    }
    default:
      add_rows(d1, 0.0, lo, hi);
  }
  if (spec_.slew) {
    const double r = *spec_.slew;
    const Eigen::SparseMatrix<double> d2 = basis_.derivative_map(2);
    if (spec_.objective == PlanObjectiveType::kMinTime) {
      add_rows(d2, 0.0, -kInfinity, 0.0, -r);  // D2 p - r T^2 <= 0
      add_rows(d2, 0.0, 0.0, kInfinity, r);    // D2 p + r T^2 >= 0
    } else {
      add_rows(d2, 0.0, -r, r);
    }
  }
  for (const auto& e : entries_) jacobian_pattern_.emplace_back(e.row(), e.col());
  for (const auto& [row, a] : quadratic_rows_) jacobian_pattern_.emplace_back(row, extra_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j <= i; ++j) hessian_pattern_.emplace_back(i, j);
}

PlanProblem::Integrals PlanProblem::integrate(const Eigen::VectorXd& p, int order) const {
  const Eigen::VectorXd v = b0_ * p, v1 = b1_ * p;
  const int q = static_cast<int>(v.size());
  Eigen::VectorXd dv(q), dv1(q), dvv(q), dvv1(q), dv1v1(q);
  Integrals result;
  for (int i = 0; i < q; ++i) {
    Integrand f;
    switch (spec_.objective) {
      case PlanObjectiveType::kYield:
        f = yield_integrand(v[i], v1[i], weight_at_nodes_[i]);
        break;
      case PlanObjectiveType::kHarvest:
        f = harvest_integrand(v[i], v1[i], weight_at_nodes_[i], spec_.dilution);
        break;
      default:
        f = demand_integrand(v[i], v1[i], demand_at_nodes_[i], spec_.dilution);
    }
    const double w = node_weights_[i];
    result.value += w * f.value;
    dv[i] = w * f.dv, dv1[i] = w * f.dv1;
    dvv[i] = w * f.dvv, dvv1[i] = w * f.dvv1, dv1v1[i] = w * f.dv1v1;
  }
  if (order < 1) return result;
  result.gradient = b0_.transpose() * dv + b1_.transpose() * dv1;
  if (order < 2) return result;
  const Eigen::MatrixXd cross = b0_.transpose() * dvv1.asDiagonal() * b1_;
  result.hessian = b0_.transpose() * dvv.asDiagonal() * b0_ + cross + cross.transpose() +
                   b1_.transpose() * dv1v1.asDiagonal() * b1_;
  return result;
}

double PlanProblem::objective(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd p = parameters(x);
  const double roughness = spec_.smoothness * p.dot(smoothing_ * p);
  switch (spec_.objective) {
    case PlanObjectiveType::kMargin:
      return -x[extra_] + roughness;
    case PlanObjectiveType::kMinTime:
      return x[extra_] + roughness / std::pow(x[extra_], 3);
    default:
      return integrate(p, 0).value + roughness;
  }
}

double PlanProblem::objective_value(const Eigen::VectorXd& x) const {
  switch (spec_.objective) {
    case PlanObjectiveType::kMargin:
    case PlanObjectiveType::kMinTime:
      return x[extra_];
    case PlanObjectiveType::kDemand:
      return integrate(parameters(x), 0).value;
    default:
      return -integrate(parameters(x), 0).value;
  }
}

Eigen::VectorXd PlanProblem::gradient(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd p = parameters(x);
  const Eigen::VectorXd rough = 2.0 * spec_.smoothness * (smoothing_ * p);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n_);
  switch (spec_.objective) {
    case PlanObjectiveType::kMargin:
      g.head(p_) = rough;
      g[extra_] = -1.0;
      break;
    case PlanObjectiveType::kMinTime: {
      const double t = x[extra_];
      g.head(p_) = rough / std::pow(t, 3);
      g[extra_] = 1.0 - 3.0 * spec_.smoothness * p.dot(smoothing_ * p) / std::pow(t, 4);
      break;
    }
    default:
      g.head(p_) = integrate(p, 1).gradient + rough;
  }
  return g;
}

Eigen::VectorXd PlanProblem::constraints(const Eigen::VectorXd& x) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(num_constraints());
  for (const auto& e : entries_) g[e.row()] += e.value() * x[e.col()];
  for (const auto& [row, a] : quadratic_rows_) g[row] += a * x[extra_] * x[extra_];
  return g;
}

Eigen::VectorXd PlanProblem::jacobian_values(const Eigen::VectorXd& x) const {
  Eigen::VectorXd values(jacobian_pattern_.size());
  std::size_t k = 0;
  for (const auto& e : entries_) values[k++] = e.value();
  for (const auto& [row, a] : quadratic_rows_) values[k++] = 2.0 * a * x[extra_];
  return values;
}

Eigen::MatrixXd PlanProblem::lagrangian_hessian(const Eigen::VectorXd& x, double sigma,
                                                const Eigen::VectorXd& lambda) const {
  const Eigen::VectorXd p = parameters(x);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n_, n_);
  const Eigen::MatrixXd rough = 2.0 * spec_.smoothness * smoothing_;
  switch (spec_.objective) {
    case PlanObjectiveType::kMargin:
      h.topLeftCorner(p_, p_) = sigma * rough;
      break;
    case PlanObjectiveType::kMinTime: {
      const double t = x[extra_], s = spec_.smoothness;
      h.topLeftCorner(p_, p_) = sigma * rough / std::pow(t, 3);
      const Eigen::VectorXd cross = sigma * (-6.0 * s / std::pow(t, 4)) * (smoothing_ * p);
      h.col(extra_).head(p_) = cross;
      h.row(extra_).head(p_) = cross.transpose();
      h(extra_, extra_) = sigma * 12.0 * s * p.dot(smoothing_ * p) / std::pow(t, 5);
      for (const auto& [row, a] : quadratic_rows_) h(extra_, extra_) += lambda[row] * 2.0 * a;
      break;
    }
    default:
      h.topLeftCorner(p_, p_) = sigma * (integrate(p, 2).hessian + rough);
  }
  return h;
}

Eigen::VectorXd PlanProblem::hessian_values(const Eigen::VectorXd& x, double sigma,
                                            const Eigen::VectorXd& lambda) const {
  const Eigen::MatrixXd h = lagrangian_hessian(x, sigma, lambda);
  Eigen::VectorXd values(hessian_pattern_.size());
  for (std::size_t k = 0; k < hessian_pattern_.size(); ++k)
    values[k] = h(hessian_pattern_[k].first, hessian_pattern_[k].second);
  return values;
}

}  // namespace yieldtrack
