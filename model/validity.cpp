#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/validity.h>

namespace yieldtrack {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Sampled {
  std::vector<double> t, ratio;
};

// v'(t), after checking y_ref(t) > 0 and both values finite.
double checked_ratio(const YieldReference& reference, double t) {
  double y = reference.value(t), dy = reference.derivative(t);
  if (!std::isfinite(y) || y <= 0) {
    throw InputError("reference", "y_ref(" + format_number(t) + ") = " + format_number(y),
                     "the reference must be positive and finite for all t >= 0");
  }
  if (!std::isfinite(dy)) {
    throw InputError("reference", "y_ref'(" + format_number(t) + ") = " + format_number(dy),
                     "the derivative of the reference must be finite");
  }
  return dy / y;
}

// The uniform grid end i / n merged with the breakpoints inside (0, end):
// built in order, no sort of the whole grid.
Sampled sample(const YieldReference& reference, double end, int samples) {
  Sampled s;
  const int n = std::max(samples, 16);
  std::vector<double> inside;
  for (double b : reference.breakpoints())
    if (b > 0 && b < end) inside.push_back(b);
  std::sort(inside.begin(), inside.end());
  s.t.reserve(n + 1 + inside.size());
  std::size_t next = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = end * i / n;
    for (; next < inside.size() && inside[next] <= t; ++next)
      if (inside[next] < t && (s.t.empty() || inside[next] > s.t.back()))
        s.t.push_back(inside[next]);
    if (s.t.empty() || t > s.t.back()) s.t.push_back(t);
  }
  s.ratio.resize(s.t.size());
  for (std::size_t i = 0; i < s.t.size(); ++i) s.ratio[i] = checked_ratio(reference, s.t[i]);
  return s;
}

// Largest value of sign * v' near each sampled local maximum, refined by Brent.
std::pair<double, double> refined_extremum(const YieldReference& reference, const Sampled& s,
                                           double sign) {
  std::size_t n = s.t.size();
  double best_t = s.t[0], best = sign * s.ratio[0];
  for (std::size_t i = 0; i < n; ++i) {
    double here = sign * s.ratio[i];
    bool left_ok = i == 0 || here > sign * s.ratio[i - 1];  // a plateau is refined once
    bool right_ok = i + 1 == n || here >= sign * s.ratio[i + 1];
    if (!left_ok || !right_ok) continue;
    double lo = s.t[i > 0 ? i - 1 : 0], hi = s.t[std::min(i + 1, n - 1)];
    double t = s.t[i];
    if (hi > lo) {
      auto f = [&](double x) { return -sign * checked_ratio(reference, x); };
      auto [x, fx] = boost::math::tools::brent_find_minima(f, lo, hi, 50);
      if (-fx > here) {
        here = -fx;
        t = x;
      }
    }
    if (here > best) {
      best = here;
      best_t = t;
    }
  }
  return {best_t, sign * best};
}

// Bisection for the boundary between a point inside (`in`) and outside (`out`).
double boundary(const std::function<bool(double)>& violates, double in, double out) {
  for (int k = 0; k < 60 && std::abs(out - in) > 1e-14 * (1 + std::abs(in)); ++k) {
    double mid = 0.5 * (in + out);
    (violates(mid) ? out : in) = mid;
  }
  return out;
}

// Violation intervals from the samples (their values tested by `outside`, no
// second evaluation), with the refined extrema that violate (`extra`, at most
// two points) inserted in order; boundaries bisected with `violates`.
std::vector<std::pair<double, double>> violation_intervals(
    const Sampled& s, const std::function<bool(double)>& outside,
    const std::function<bool(double)>& violates, std::vector<double> extra) {
  if (extra.empty() && std::none_of(s.ratio.begin(), s.ratio.end(), outside)) return {};
  std::sort(extra.begin(), extra.end());
  std::vector<double> t;
  std::vector<bool> bad;
  t.reserve(s.t.size() + extra.size());
  bad.reserve(s.t.size() + extra.size());
  std::size_t e = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    for (; e < extra.size() && extra[e] <= s.t[i]; ++e)
      if (extra[e] < s.t[i]) t.push_back(extra[e]), bad.push_back(true);
    t.push_back(s.t[i]), bad.push_back(outside(s.ratio[i]));
  }
  std::vector<std::pair<double, double>> intervals;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!bad[i]) continue;
    double start = i == 0 ? t[0] : boundary(violates, t[i - 1], t[i]);
    std::size_t j = i;
    while (j + 1 < t.size() && bad[j + 1]) ++j;
    double end = j + 1 == t.size() ? t[j] : boundary(violates, t[j + 1], t[j]);
    intervals.emplace_back(start, end);
    i = j;
  }
  return intervals;
}

std::string describe(const ValidityReport& r) {
  std::ostringstream out;
  out << (r.in_class ? "in class Y"
          : r.proven ? "NOT in class Y"
                     : "class Y NOT PROVEN")
      << ": y_ref'/y_ref in [" << significant(r.inf_ratio) << ", " << significant(r.sup_ratio)
      << "], limits (" << significant(r.limit_lower) << ", " << significant(r.limit_upper)
      << "), margins " << significant(r.margin_lower) << " (upper limit) and "
      << significant(r.margin_upper) << " (lower limit)";
  if (!r.violations.empty()) {
    out << "; violated on";
    for (auto [a, b] : r.violations) {
      out << " [" << significant(a) << ", " << (std::isinf(b) ? "inf" : significant(b)) << "]";
    }
    out << "; t_crit = " << (std::isinf(r.t_crit) ? "never" : significant(r.t_crit));
  }
  if (!r.exhaustive) out << "; checked on [0, " << significant(r.checked_until) << "] only";
  if (!r.reason.empty() && !r.violations.empty()) return out.str();  // the intervals say it
  if (!r.reason.empty()) out << "; " << r.reason;
  return out.str();
}

// proven / checked_window / reason, from what was covered and what was found.
void settle_proof(ValidityReport& r, const std::string& smoothness_defect) {
  const bool violated = !r.in_class;
  if (!smoothness_defect.empty()) {
    r.in_class = false;
    r.proven = true;
    r.reason = "y_ref is not C1 (the class Y needs y_ref' continuous): " + smoothness_defect;
  } else if (violated) {
    r.proven = true;
    r.reason = "y_ref'/y_ref leaves the open interval (D* - D_max, D* - D_min)";
  } else if (!r.exhaustive) {
    r.in_class = false;
    r.proven = false;
    r.reason =
        "the tail is unbounded (no verified constant_after or periodic tail): y_ref'/y_ref "
        "stays in the class on [0, " +
        format_number(r.checked_until) +
        "] but nothing is known after it, so membership in Y for all t is not proven";
  } else {
    r.proven = true;
  }
  r.checked_window = {0.0, r.proven ? kInfinity : r.checked_until};
}

// Without exact bounds inside the limits: sup and inf of v' from the samples
// (each local extremum refined), overridden by the exact range where there is
// one, and the intervals where v' leaves the limits.
std::vector<std::pair<double, double>> sampled_range_and_violations(
    ValidityReport& r, const YieldReference& reference, double end, const ValidityOptions& options,
    const std::optional<std::pair<double, double>>& exact) {
  Sampled s = sample(reference, end, end > 0 ? options.samples : 0);
  auto [t_max, sup] = refined_extremum(reference, s, 1.0);
  auto [t_min, inf] = refined_extremum(reference, s, -1.0);
  if (reference.tail().kind == ReferenceTail::Kind::kConstantAfter) {
    sup = std::max(sup, 0.0);
    inf = std::min(inf, 0.0);
  }
  if (exact) std::tie(inf, sup) = *exact;
  r.sup_ratio = sup;
  r.inf_ratio = inf;
  auto outside = [&](double v) { return v >= r.limit_upper || v <= r.limit_lower; };
  auto violates = [&](double t) { return outside(checked_ratio(reference, t)); };
  std::vector<double> extra;
  for (double t : {t_max, t_min}) {
    if (violates(t)) extra.push_back(t);
  }
  return end > 0 ? violation_intervals(s, outside, violates, extra)
                 : std::vector<std::pair<double, double>>{};
}

}  // namespace

ValidityReport check_validity(const YieldReference& reference, double equilibrium_dilution,
                              double dilution_min, double dilution_max,
                              const ValidityOptions& options) {
  ValidityReport r;
  r.limit_lower = equilibrium_dilution - dilution_max;
  r.limit_upper = equilibrium_dilution - dilution_min;
  ReferenceTail tail = reference.tail();
  double end = tail.kind == ReferenceTail::Kind::kUnbounded
                   ? std::max(tail.time, options.horizon_for_unbounded)
                   : tail.time;
  if (tail.kind == ReferenceTail::Kind::kPeriodic && !(end > 0)) {
    throw InputError("reference", format_number(end), "a periodic reference needs a period > 0");
  }
  r.checked_until = end;
  const auto exact = reference.exact_log_derivative_range();
  r.exhaustive = exact.has_value() || tail.kind != ReferenceTail::Kind::kUnbounded;
  const bool exactly_inside =
      exact && exact->first > r.limit_lower && exact->second < r.limit_upper;
  if (exactly_inside) {  // no violation to locate: the exact range is the whole answer
    std::tie(r.inf_ratio, r.sup_ratio) = *exact;
  } else {
    r.violations = sampled_range_and_violations(r, reference, end, options, exact);
  }
  r.margin_lower = r.limit_upper - r.sup_ratio;
  r.margin_upper = r.inf_ratio - r.limit_lower;
  const bool constant_tail = tail.kind == ReferenceTail::Kind::kConstantAfter;
  bool tail_violates = constant_tail && (0.0 >= r.limit_upper || 0.0 <= r.limit_lower);
  if (tail_violates) r.violations.emplace_back(end, kInfinity);
  bool periodic = tail.kind == ReferenceTail::Kind::kPeriodic;
  bool open_end = tail.kind == ReferenceTail::Kind::kUnbounded && !r.violations.empty() &&
                  r.violations.back().second >= end;
  if (open_end) r.violations.back().second = kInfinity;
  if (r.violations.empty()) {
    r.t_crit = 0;
  } else if (periodic) {
    r.t_crit = kInfinity;
  } else {
    r.t_crit = r.violations.back().second;
  }
  r.in_class = r.violations.empty() && r.sup_ratio < r.limit_upper && r.inf_ratio > r.limit_lower;
  settle_proof(r, reference.smoothness_defect());
  r.message = describe(r);
  if (open_end) r.message += " (still violated at the end of the checked interval)";
  if (periodic && !r.violations.empty()) r.message += " (repeats every period)";
  return r;
}

}  // namespace yieldtrack
