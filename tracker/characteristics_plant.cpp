#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/tracker/characteristics_plant.h>

namespace yieldtrack {
namespace {

// Lagrange basis weights on nodes 0..p at local abscissa x.
void lagrange_weights(int p, double x, double* w) {
  for (int r = 0; r <= p; ++r) {
    double value = 1.0;
    for (int s = 0; s <= p; ++s) {
      if (s != r) value *= (x - s) / static_cast<double>(r - s);
    }
    w[r] = value;
  }
}

void validate(const CharacteristicsOptions& o) {
  if (o.steps_per_unit_age &&
      (!(*o.steps_per_unit_age > 0) || !std::isfinite(*o.steps_per_unit_age))) {
    throw InputError("simulation.steps_per_age", format_number(*o.steps_per_unit_age),
                     "must be a positive number");
  }
  if (o.degree < 1 || o.degree > 12) {
    throw InputError("simulation.degree", std::to_string(o.degree), "must be in [1, 12]");
  }
  if (o.gauss_points < 2 || o.gauss_points > 20) {
    throw InputError("simulation.gauss_points", std::to_string(o.gauss_points),
                     "must be in [2, 20]");
  }
}

}  // namespace

double resolved_steps_per_unit_age(const CharacteristicsOptions& options, double age_max) {
  return options.steps_per_unit_age.value_or(64.0 / age_max);
}

CharacteristicsPlant::CharacteristicsPlant(const Equilibrium& equilibrium, const AgeFunction& x0,
                                           double horizon, const CharacteristicsOptions& options)
    : x0_(x0), equilibrium_(std::make_shared<Equilibrium>(equilibrium)) {
  validate(options);
  if (!(horizon > 0) || !std::isfinite(horizon)) {
    throw InputError("simulation.horizon", format_number(horizon), "must be positive");
  }
  age_max_ = equilibrium.model().age_max;
  dilution_ = equilibrium.dilution();
  horizon_ = horizon;
  p_ = options.degree;
  q_ = options.gauss_points;
  m_ = std::max(p_ + 1, static_cast<int>(
                            std::ceil(age_max_ * resolved_steps_per_unit_age(options, age_max_))));
  dt_ = age_max_ / m_;
  // Whole segments [j A, (j + 1) A], the last one ending beyond the horizon.
  int segments = static_cast<int>(std::ceil((horizon + dt_) / age_max_));
  nodes_ = std::max(segments, 2) * m_;
  projection_ = equilibrium.projection([&](double a) { return x0(a); });
  if (!(projection_ > 0) || !std::isfinite(projection_)) {
    throw InputError("initial_profile", format_number(projection_),
                     "Pi(x0) must be positive (the profile carries no reproducing mass)");
  }
  find_segments(x0);
  precompute_panels(equilibrium, x0);
  precompute_weights();
  solve_renewal();
  compute_output();
}

void CharacteristicsPlant::find_segments(const AgeFunction& x0) {
  // psi and h lose smoothness at t = j A and, for a kink of x0 at age e, at
  // t = j A - e. Such times on the grid end a segment (stencils stay inside).
  std::vector<int> candidates;
  for (int j = 0; j * m_ <= nodes_; ++j) candidates.push_back(j * m_);
  for (double e : x0.breakpoints()) {
    double r = (age_max_ - e) / dt_;
    int k = static_cast<int>(std::lround(r));
    if (e <= 0 || e >= age_max_ || std::abs(r - k) > 1e-9) continue;
    for (int node = k; node < nodes_; node += m_) candidates.push_back(node);
  }
  std::sort(candidates.begin(), candidates.end());
  boundaries_ = {0};
  for (int c : candidates) {
    if (c - boundaries_.back() >= p_) {
      boundaries_.push_back(c);
    } else if (c % m_ == 0 && boundaries_.size() > 1) {
      boundaries_.back() = c;  // a multiple of A wins over a nearby kink
    }
  }
  if (boundaries_.back() != nodes_) boundaries_.back() = nodes_;
}

std::pair<int, int> CharacteristicsPlant::segment(int interval) const {
  auto it = std::upper_bound(boundaries_.begin(), boundaries_.end(), interval);
  return {*(it - 1), *it};
}

void CharacteristicsPlant::precompute_panels(const Equilibrium& equilibrium,
                                             const AgeFunction& x0) {
  QuadratureRule unit = gauss_legendre_rule(0.0, 1.0, 1, q_);
  gauss_x_.assign(unit.nodes.data(), unit.nodes.data() + q_);
  gauss_w_.assign(unit.weights.data(), unit.weights.data() + q_);
  kernel_.resize(m_ * q_);
  output_kernel_.resize(m_ * q_);
  psi0_.resize(m_ * q_);
  for (int j = 0; j < m_; ++j) {
    for (int k = 0; k < q_; ++k) {
      double a = (j + gauss_x_[k]) * dt_;
      int idx = j * q_ + k;
      kernel_[idx] = equilibrium.normalised_kernel(a);
      output_kernel_[idx] = equilibrium.output_kernel(a);
      psi0_[idx] = x0(a) / (equilibrium.profile(a) * projection_) - 1.0;
    }
  }
}

void CharacteristicsPlant::precompute_weights() {
  // Panel j at Gauss node k evaluates psi at (i + 1 - xi_k) dt, i = n - j - 1.
  lagrange_.resize(p_ * q_ * (p_ + 1));
  for (int offset = 0; offset < p_; ++offset) {
    for (int k = 0; k < q_; ++k) {
      lagrange_weights(p_, offset + 1.0 - gauss_x_[k], &lagrange_[(offset * q_ + k) * (p_ + 1)]);
    }
  }
}

CharacteristicsPlant::Stencil CharacteristicsPlant::stencil(int interval, int k, int hi) const {
  auto [lo, end] = segment(interval);
  int top = std::min(end, hi);
  int start = std::clamp(interval - (p_ - 1) / 2, lo, top - p_);
  int offset = interval - start;
  return {start, &lagrange_[(offset * q_ + k) * (p_ + 1)]};
}

double CharacteristicsPlant::history_integral(const std::vector<double>& kernel, int n) const {
  double sum = 0.0;
  for (int i = 0; i + n < m_; ++i) {
    for (int k = 0; k < q_; ++k) {
      sum += gauss_w_[k] * kernel[(i + n) * q_ + k] * psi0_[i * q_ + k];
    }
  }
  return sum * dt_;
}

void CharacteristicsPlant::accumulate_row(const std::vector<double>& kernel, int n, int hi,
                                          std::vector<double>& row) const {
  int panels = std::min(n, m_);
  for (int j = 0; j < panels; ++j) {
    int interval = n - j - 1;
    for (int k = 0; k < q_; ++k) {
      double c = dt_ * gauss_w_[k] * kernel[j * q_ + k];
      Stencil s = stencil(interval, k, hi);
      for (int r = 0; r <= p_; ++r) row[s.start + r] += c * s.weights[r];
    }
  }
}

void CharacteristicsPlant::solve_renewal() {
  psi_.assign(nodes_ + 1, 0.0);
  psi_[0] = history_integral(kernel_, 0);  // psi(0+) = int k~ psi0 (= psi0(0) under A3)
  std::vector<double> row(nodes_ + 1, 0.0);
  auto clear = [&](int from, int to) {
    std::fill(row.begin() + std::max(0, from), row.begin() + to + 1, 0.0);
  };
  int n = 1;
  while (n <= nodes_) {
    bool block_start = std::binary_search(boundaries_.begin(), boundaries_.end() - 1, n - 1);
    if (block_start) {
      // Unknowns psi_n .. psi_{n+p-1}, stencils closed at hi = n - 1 + p.
      int s = n - 1, hi = s + p_;
      Eigen::MatrixXd matrix = Eigen::MatrixXd::Identity(p_, p_);
      Eigen::VectorXd rhs(p_);
      for (int r = 0; r < p_; ++r) {
        int node = n + r;
        clear(node - m_ - p_ - 1, hi);
        accumulate_row(kernel_, node, hi, row);
        rhs(r) = history_integral(kernel_, node);
        for (int idx = std::max(0, node - m_ - p_ - 1); idx <= s; ++idx) {
          rhs(r) += row[idx] * psi_[idx];
        }
        for (int c = 0; c < p_; ++c) matrix(r, c) -= row[s + 1 + c];
      }
      Eigen::VectorXd solution = matrix.partialPivLu().solve(rhs);
      for (int r = 0; r < p_; ++r) psi_[n + r] = solution(r);
      n += p_;
      continue;
    }
    clear(n - m_ - p_ - 1, n);
    accumulate_row(kernel_, n, n, row);
    double value = history_integral(kernel_, n);
    for (int idx = std::max(0, n - m_ - p_ - 1); idx < n; ++idx) value += row[idx] * psi_[idx];
    psi_[n] = value / (1.0 - row[n]);
    ++n;
  }
  for (double v : psi_) {
    if (!std::isfinite(v)) throw NumericalError("characteristics plant: non-finite psi");
  }
}

void CharacteristicsPlant::compute_output() {
  h_.assign(nodes_ + 1, 0.0);
  std::vector<double> row(nodes_ + 1, 0.0);
  for (int n = 0; n <= nodes_; ++n) {
    int from = std::max(0, n - m_ - p_ - 1);
    std::fill(row.begin() + from, row.end(), 0.0);
    accumulate_row(output_kernel_, n, nodes_, row);
    double integral = history_integral(output_kernel_, n);
    for (int idx = from; idx <= nodes_; ++idx) integral += row[idx] * psi_[idx];
    h_[n] = projection_ * (1.0 + integral);
  }
}

double CharacteristicsPlant::interpolate(const std::vector<double>& values, double t) const {
  double x = t / dt_;
  int interval = std::clamp(static_cast<int>(std::floor(x)), 0, nodes_ - 1);
  auto [lo, top] = segment(interval);
  int start = std::clamp(interval - (p_ - 1) / 2, lo, top - p_);
  double w[16];
  lagrange_weights(p_, x - start, w);
  double sum = 0.0;
  for (int r = 0; r <= p_; ++r) sum += w[r] * values[start + r];
  return sum;
}

double CharacteristicsPlant::free_output(double t) const { return interpolate(h_, t); }

double CharacteristicsPlant::psi(double tau) const {
  if (tau < 0) {
    double a = std::min(-tau, age_max_);
    return x0_(a) / (equilibrium_->profile(a) * projection_) - 1.0;
  }
  return interpolate(psi_, tau);
}

}  // namespace yieldtrack
