#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <yieldtrack/model/bspline_basis.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

void check_shape(int degree, int intervals, double end) {
  if (degree < 1) throw InputError("degree", std::to_string(degree), "must be >= 1");
  if (intervals < 1) throw InputError("knots", std::to_string(intervals), "must be >= 1");
  if (!(end > 0.0) || !std::isfinite(end))
    throw InputError("horizon", format_number(end), "must be positive and finite");
}

// One differentiation step on knots u (degree d, n coefficients): rows i - 1 =
// d (e_i - e_{i-1}) / (u_{i+d} - u_i), i = 1..n-1 (zero rows on empty supports).
Eigen::SparseMatrix<double> derivative_step(const Eigen::VectorXd& u, int d) {
  const int n = static_cast<int>(u.size()) - d - 1;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 1; i < n; ++i) {
    const double width = u[i + d] - u[i];
    if (width <= 0.0) continue;
    entries.emplace_back(i - 1, i, d / width);
    entries.emplace_back(i - 1, i - 1, -d / width);
  }
  Eigen::SparseMatrix<double> step(n - 1, n);
  step.setFromTriplets(entries.begin(), entries.end());
  return step;
}

}  // namespace

BsplineBasis::BsplineBasis(int degree, int intervals, double end, bool periodic,
                           Eigen::VectorXd knots)
    : degree_(degree),
      intervals_(intervals),
      end_(end),
      periodic_(periodic),
      knots_(std::move(knots)) {
  const int n = num_basis(), p = num_parameters();
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) entries.emplace_back(i, periodic_ ? i % intervals_ : i, 1.0);
  expansion_.resize(n, p);
  expansion_.setFromTriplets(entries.begin(), entries.end());

  Eigen::SparseMatrix<double> map = expansion_;
  Eigen::VectorXd u = knots_;
  for (int r = 0; r <= degree_; ++r) {
    derivative_knots_.push_back(u);
    parameter_maps_.push_back(map);
    if (r == degree_) break;
    map = (derivative_step(u, degree_ - r) * map).pruned();
    u = u.segment(1, u.size() - 2).eval();
  }
}

BsplineBasis BsplineBasis::clamped(int degree, int intervals, double end) {
  check_shape(degree, intervals, end);
  Eigen::VectorXd knots(intervals + 2 * degree + 1);
  for (int j = 0; j < knots.size(); ++j) {
    const int i = std::clamp(j - degree, 0, intervals);
    knots[j] = i == intervals ? end : end * i / intervals;
  }
  return BsplineBasis(degree, intervals, end, false, std::move(knots));
}

BsplineBasis BsplineBasis::periodic(int degree, int intervals, double period) {
  check_shape(degree, intervals, period);
  Eigen::VectorXd knots(intervals + 2 * degree + 1);
  for (int j = 0; j < knots.size(); ++j)
    knots[j] = j - degree == intervals ? period : period * (j - degree) / intervals;
  return BsplineBasis(degree, intervals, period, true, std::move(knots));
}

int BsplineBasis::num_parameters() const { return periodic_ ? intervals_ : num_basis(); }

std::vector<double> BsplineBasis::breakpoints() const {
  std::vector<double> points;
  for (int j = degree_; j <= num_basis(); ++j)
    if (points.empty() || knots_[j] > points.back()) points.push_back(knots_[j]);
  return points;
}

double BsplineBasis::reduce(double t) const {
  if (!std::isfinite(t)) throw NumericalError("B-spline evaluated at a non-finite time");
  if (periodic_) {
    double r = t - end_ * std::floor(t / end_);
    return std::clamp(r, 0.0, end_);
  }
  const double slack = 1e-12 * end_;
  if (t < -slack || t > end_ + slack)
    throw NumericalError("B-spline evaluated at t = " + format_number(t) + " outside [0, " +
                         format_number(end_) + "]");
  return std::clamp(t, 0.0, end_);
}

int BsplineBasis::span(double t) const {
  const int n = num_basis();
  // Last j in [k, N-1] with t_j <= t and t_j < t_{j+1}.
  auto first = knots_.data() + degree_, last = knots_.data() + n;
  int j = static_cast<int>(std::upper_bound(first, last, t) - knots_.data()) - 1;
  j = std::clamp(j, degree_, n - 1);
  while (j > degree_ && knots_[j] >= knots_[j + 1]) --j;
  return j;
}

int BsplineBasis::local_basis(const Eigen::VectorXd& knots, int degree, double t, double* local,
                              double* left, double* right) {
  const int n = static_cast<int>(knots.size()) - degree - 1;
  int j = static_cast<int>(std::upper_bound(knots.data() + degree, knots.data() + n, t) -
                           knots.data()) -
          1;
  j = std::clamp(j, degree, n - 1);
  while (j > degree && knots[j] >= knots[j + 1]) --j;
  local[0] = 1.0;
  for (int r = 1; r <= degree; ++r) {
    left[r] = t - knots[j + 1 - r];
    right[r] = knots[j + r] - t;
    double saved = 0.0;
    for (int s = 0; s < r; ++s) {
      const double denominator = right[s + 1] + left[r - s];
      const double temp = denominator != 0.0 ? local[s] / denominator : 0.0;
      local[s] = saved + right[s + 1] * temp;
      saved = left[r - s] * temp;
    }
    local[r] = saved;
  }
  return j;
}

Eigen::VectorXd BsplineBasis::de_boor_values(const Eigen::VectorXd& knots, int degree, double t) {
  const int n = static_cast<int>(knots.size()) - degree - 1;
  Eigen::VectorXd values = Eigen::VectorXd::Zero(n);
  std::vector<double> local(degree + 1), left(degree + 1), right(degree + 1);
  const int j = local_basis(knots, degree, t, local.data(), left.data(), right.data());
  for (int s = 0; s <= degree; ++s) values[j - degree + s] = local[s];
  return values;
}

Eigen::VectorXd BsplineBasis::basis_values(double t, int derivative) const {
  if (derivative < 0 || derivative > degree_) return Eigen::VectorXd::Zero(num_parameters());
  const double x = reduce(t);
  const Eigen::VectorXd values =
      de_boor_values(derivative_knots_[derivative], degree_ - derivative, x);
  return parameter_maps_[derivative].transpose() * values;
}

double BsplineBasis::evaluate(const Eigen::VectorXd& parameters, double t, int derivative) const {
  if (derivative < 0 || derivative > degree_) return 0.0;
  return evaluate_coefficients(derivative_coefficients(parameters, derivative), t, derivative);
}

Eigen::VectorXd BsplineBasis::derivative_coefficients(const Eigen::VectorXd& parameters,
                                                      int derivative) const {
  return parameter_maps_.at(derivative) * parameters;
}

double BsplineBasis::evaluate_coefficients(const Eigen::VectorXd& coefficients, double t,
                                           int derivative) const {
  if (derivative < 0 || derivative > degree_) return 0.0;
  const int degree = degree_ - derivative;
  constexpr int kOnStack = 16;
  std::array<double, 3 * kOnStack> fixed;
  std::vector<double> large(degree < kOnStack ? 0 : 3 * (degree + 1));
  double* local = degree < kOnStack ? fixed.data() : large.data();
  const int size = degree < kOnStack ? kOnStack : degree + 1;
  const int j = local_basis(derivative_knots_[derivative], degree, reduce(t), local, local + size,
                            local + 2 * size);
  double sum = 0.0;
  for (int s = 0; s <= degree; ++s) sum += local[s] * coefficients[j - degree + s];
  return sum;
}

Eigen::SparseMatrix<double> BsplineBasis::derivative_map(int derivative) const {
  const Eigen::SparseMatrix<double>& map = parameter_maps_.at(derivative);
  if (!periodic_) return map;
  return map.topRows(intervals_);
}

Eigen::VectorXd BsplineBasis::derivative_knots(int derivative) const {
  return derivative_knots_.at(derivative);
}

Eigen::SparseMatrix<double> BsplineBasis::full_derivative_map(int derivative) const {
  Eigen::SparseMatrix<double> map(num_basis(), num_basis());
  map.setIdentity();
  Eigen::VectorXd u = knots_;
  for (int r = 0; r < derivative; ++r) {
    map = (derivative_step(u, degree_ - r) * map).pruned();
    u = u.segment(1, u.size() - 2).eval();
  }
  return map;
}

}  // namespace yieldtrack
