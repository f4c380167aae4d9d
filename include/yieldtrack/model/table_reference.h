// A yield reference fitted to a table of samples (t_i, y_i), i = 0..N-1
// (a schedule or measured data; docs/tracking.md, "References from data").
//
// v = ln y_ref is a clamped cubic B-spline on [0, T], T = t_{N-1}, with n
// equal knot spans: the planner's representation (BsplineLogReference), so
// the exact validity check of its derivative applies. It minimises
//   (1/N) sum_i (v(t_i) - ln y_i)^2 + lambda int_0^T v''(t)^2 dt       (table_fit)
// subject to v'(T) = 0, so that the reference held at y_ref(T) after T is
// C^1 (the class Y needs y_ref in C^1; the cubic is C^2 inside [0, T]).
// lambda = smoothing >= 0 (time^3). Knot rule (without an explicit count):
//   n = clamp(floor((N - 1) / 2), 1, 400)
// (about two samples per span), reduced while a span holds no sample.
// The residual ln y_fit(t_i) - ln y_i is reported (max |.| and rms).
// Data rules: t_0 = 0, t strictly increasing, every value finite, y > 0,
// N >= n + 3 (the number of spline coefficients), N <= 100000.
//
// Thread safety: TableReference is immutable after construction; the
// functions keep no state. Safe to share and call from any thread.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/bspline_reference.h>

namespace yieldtrack {

struct TableFitOptions {
  std::optional<int> intervals;  // n; empty: the knot rule above
  double smoothing = 0.0;        // lambda
};

struct TableFit {
  std::string source;  // where the table came from (a file name), informative
  int points = 0;      // N
  int intervals = 0;   // n
  double smoothing = 0.0;
  double max_abs_log_residual = 0.0;  // max_i |v(t_i) - ln y_i|
  double rms_log_residual = 0.0;      // sqrt((1/N) sum_i (v(t_i) - ln y_i)^2)
};

// The first sample that breaks a data rule: index i, column ("t" or "y") and rule.
struct TableDefect {
  std::size_t index = 0;
  std::string column, rule;
};
// `needed`: the least number of samples (n + 3). Empty when the table is usable.
std::optional<TableDefect> find_table_defect(const std::vector<double>& t,
                                             const std::vector<double>& y, std::size_t needed);
// The knot rule: n for N samples at times t (before the empty-span reduction).
int default_table_intervals(std::size_t points);

class TableReference : public BsplineLogReference {
 public:
  TableReference(BsplineBasis basis, Eigen::VectorXd parameters, TableFit fit)
      : BsplineLogReference(std::move(basis), std::move(parameters)), fit_(std::move(fit)) {}
  const TableFit& fit() const { return fit_; }
  std::string type() const override { return "table"; }

 private:
  TableFit fit_;
};

// The fit (table_fit). InputError: "t[i]"/"y[i]" for a defect, "knots" for a
// count < 1 or too large for the data, "smoothing" for lambda < 0 or not finite.
std::shared_ptr<const TableReference> fit_table_reference(const std::vector<double>& t,
                                                          const std::vector<double>& y,
                                                          const TableFitOptions& options = {},
                                                          std::string source = "");

}  // namespace yieldtrack
