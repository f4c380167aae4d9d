// The reactor log's checks and its integrated dilution (identify/reactor_log.h).
#include <cmath>

#include <yieldtrack/identify/reactor_log.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

std::string ReactorLog::field(std::size_t i, const std::string& column) const {
  if (i < rows.size())
    return path + ": " + source + ", row " + std::to_string(rows[i]) + ", column " + column;
  return path + "." + column + "[" + std::to_string(i) + "]";
}

std::vector<std::size_t> ReactorLog::measured() const {
  std::vector<std::size_t> rows_measured;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::isfinite(y[i])) rows_measured.push_back(i);
  return rows_measured;
}

std::vector<double> cumulative_dilution(const ReactorLog& log) {
  std::vector<double> theta(log.size(), 0.0);
  for (std::size_t i = 1; i < log.size(); ++i)
    theta[i] = theta[i - 1] + log.dilution[i - 1] * (log.t[i] - log.t[i - 1]);
  return theta;
}

namespace {

void check_sizes(const ReactorLog& log) {
  const std::size_t n = log.t.size();
  if (log.dilution.size() != n || log.y.size() != n || (!log.rows.empty() && log.rows.size() != n))
    throw InputError(log.path, std::to_string(n) + " times",
                     "t, D and y must have one entry per row (" +
                         std::to_string(log.dilution.size()) + " D, " +
                         std::to_string(log.y.size()) + " y)");
  if (n < 2)
    throw InputError(log.path, std::to_string(n) + " rows",
                     "a reactor log needs at least two rows (t, D, y)");
}

void check_time(const ReactorLog& log, std::size_t i) {
  const double t = log.t[i];
  if (!std::isfinite(t)) throw InputError(log.field(i, "t"), format_number(t), "must be finite");
  if (i > 0 && !(t > log.t[i - 1]))
    throw InputError(log.field(i, "t"), format_number(t),
                     "time must increase strictly from row to row (the row before has t = " +
                         format_number(log.t[i - 1]) + ")");
}

void check_dilution(const ReactorLog& log, std::size_t i, double d_min, double d_max) {
  const double d = log.dilution[i];
  if (!std::isfinite(d)) throw InputError(log.field(i, "D"), format_number(d), "must be finite");
  if (d < d_min || d > d_max)
    throw InputError(log.field(i, "D"), format_number(d),
                     "the dilution must lie inside the model's dilution_bounds [" +
                         format_number(d_min) + ", " + format_number(d_max) + "]");
}

void check_yield(const ReactorLog& log, std::size_t i) {
  const double y = log.y[i];
  if (std::isnan(y)) return;  // not measured
  if (!std::isfinite(y) || !(y > 0))
    throw InputError(log.field(i, "y"), format_number(y),
                     "a measured yield must be finite and positive (leave the cell empty where "
                     "nothing was measured)");
}

}  // namespace

void check_reactor_log(const ReactorLog& log, double dilution_min, double dilution_max) {
  check_sizes(log);
  for (std::size_t i = 0; i < log.size(); ++i) {
    check_time(log, i);
    check_dilution(log, i, dilution_min, dilution_max);
    check_yield(log, i);
  }
  if (log.measured().empty())
    throw InputError(log.field(0, "y"), "empty", "the log has no measured yield (column y)");
}

}  // namespace yieldtrack
