#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/table_reference.h>

namespace yieldtrack {
namespace {

constexpr int kDegree = 3;
constexpr std::size_t kMaxPoints = 100000;

// The basis values mapped to the free parameters q of the constraint
// v'(T) = 0, i.e. c_{P-1} = c_{P-2}: c = S q, returns S^T b.
Eigen::VectorXd constrained(const Eigen::VectorXd& b) {
  Eigen::VectorXd q = b.head(b.size() - 1);
  q[q.size() - 1] += b[b.size() - 1];
  return q;
}

// H += weight q q^T over the non-zero entries of q (a B-spline has at most k + 1).
void add_outer(Eigen::MatrixXd& h, const Eigen::VectorXd& q, double weight) {
  std::vector<Eigen::Index> nonzero;
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (q[i] != 0.0) nonzero.push_back(i);
  for (Eigen::Index i : nonzero)
    for (Eigen::Index j : nonzero) h(i, j) += weight * q[i] * q[j];
}

// int_0^T v''^2 dt as q^T G q: v'' is linear on each span, so two Gauss points are exact.
Eigen::MatrixXd curvature_gram(const BsplineBasis& basis) {
  const Eigen::Index size = basis.num_parameters() - 1;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(size, size);
  const std::vector<double> points = basis.breakpoints();
  for (std::size_t s = 0; s + 1 < points.size(); ++s) {
    const double mid = 0.5 * (points[s] + points[s + 1]), half = 0.5 * (points[s + 1] - points[s]);
    for (double x : {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)})
      add_outer(g, constrained(basis.basis_values(mid + x * half, 2)), half);
  }
  return g;
}

bool every_span_has_a_sample(const std::vector<double>& t, int intervals) {
  std::vector<bool> seen(intervals, false);
  const double T = t.back();
  for (double time : t)
    seen[std::min(intervals - 1, static_cast<int>(time / T * intervals))] = true;
  return std::all_of(seen.begin(), seen.end(), [](bool b) { return b; });
}

int chosen_intervals(const std::vector<double>& t, const TableFitOptions& options) {
  if (options.intervals) {
    if (*options.intervals < 1)
      throw InputError("knots", std::to_string(*options.intervals), "must be >= 1 knot span");
    return *options.intervals;
  }
  int n = default_table_intervals(t.size());
  while (n > 1 && !every_span_has_a_sample(t, n)) --n;
  return n;
}

void check_table(const std::vector<double>& t, const std::vector<double>& y, int intervals) {
  if (t.size() > kMaxPoints)
    throw InputError("t", std::to_string(t.size()) + " samples",
                     "at most " + std::to_string(kMaxPoints) + " samples");
  if (auto defect = find_table_defect(t, y, static_cast<std::size_t>(intervals) + kDegree)) {
    const std::vector<double>& column = defect->column == "t" ? t : y;
    const std::string value =
        defect->index < column.size() ? format_number(column[defect->index]) : "missing";
    throw InputError(defect->column + "[" + std::to_string(defect->index) + "]", value,
                     defect->rule);
  }
}

}  // namespace

int default_table_intervals(std::size_t points) {
  return std::clamp(static_cast<int>((points - 1) / 2), 1, 400);
}

std::optional<TableDefect> find_table_defect(const std::vector<double>& t,
                                             const std::vector<double>& y, std::size_t needed) {
  const std::size_t n = std::min(t.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) return TableDefect{i, "t", "must be a finite number"};
    if (i == 0 && t[i] != 0.0)
      return TableDefect{i, "t", "the first time must be 0 (the reference starts at t = 0)"};
    if (i > 0 && !(t[i] > t[i - 1]))
      return TableDefect{i, "t",
                         "times must increase strictly (previous " + format_number(t[i - 1]) + ")"};
    if (!std::isfinite(y[i])) return TableDefect{i, "y", "must be a finite number"};
    if (!(y[i] > 0.0)) return TableDefect{i, "y", "must be > 0 (the fit is in ln y)"};
  }
  if (t.size() != y.size()) return TableDefect{n, t.size() < y.size() ? "t" : "y", "missing"};
  if (n < needed)
    return TableDefect{n, "t",
                       "a cubic fit with " + std::to_string(needed - kDegree) +
                           " knot span(s) needs at least " + std::to_string(needed) +
                           " samples, the table has " + std::to_string(n)};
  return std::nullopt;
}

std::shared_ptr<const TableReference> fit_table_reference(const std::vector<double>& t,
                                                          const std::vector<double>& y,
                                                          const TableFitOptions& options,
                                                          std::string source) {
  if (!(options.smoothing >= 0.0) || !std::isfinite(options.smoothing))
    throw InputError("smoothing", format_number(options.smoothing), "must be finite and >= 0");
  check_table(t, y, 1);
  const int intervals = chosen_intervals(t, options);
  check_table(t, y, intervals);
  BsplineBasis basis = BsplineBasis::clamped(kDegree, intervals, t.back());
  const Eigen::Index size = basis.num_parameters() - 1;
  const double N = static_cast<double>(t.size());
  Eigen::MatrixXd h = options.smoothing * curvature_gram(basis);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::VectorXd q = constrained(basis.basis_values(t[i]));
    add_outer(h, q, 1.0 / N);
    rhs += q * (std::log(y[i]) / N);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(h);
  if (qr.rank() < size)
    throw InputError("knots", std::to_string(intervals),
                     "leaves the fit undetermined (a knot span without samples); use fewer "
                     "knot spans or smoothing > 0");
  const Eigen::VectorXd q = qr.solve(rhs);
  Eigen::VectorXd p(size + 1);
  p << q, q[size - 1];
  TableFit fit{std::move(source), static_cast<int>(t.size()), intervals, options.smoothing, 0, 0};
  double squares = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double r = basis.evaluate(p, t[i]) - std::log(y[i]);
    fit.max_abs_log_residual = std::max(fit.max_abs_log_residual, std::abs(r));
    squares += r * r;
  }
  fit.rms_log_residual = std::sqrt(squares / N);
  return std::make_shared<TableReference>(std::move(basis), std::move(p), std::move(fit));
}

}  // namespace yieldtrack
