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

// How the range of v' was found, which decides what can be proven.
enum class Coverage {
  kExact,     // the reference's exact bounds
  kEnclosed,  // branch and bound on enclosures over the whole structural domain
  kSampled,   // a structural tail but no enclosure: samples only
  kWindow,    // an unbounded tail: samples on a window only
};

struct Found {
  std::vector<std::pair<double, double>> violations;
  double sup = 0, inf = 0;  // the extreme values reached (samples, point enclosures, exact)
};

std::string bracket_text(std::pair<double, double> b) {
  auto end = [](double x) {
    return std::isinf(x) ? std::string(x > 0 ? "inf" : "-inf") : significant(x);
  };
  return "[" + end(b.first) + ", " + end(b.second) + "]";
}

std::string not_proven_reason(const ValidityReport& r, Coverage coverage, int samples) {
  const std::string window = "[0, " + format_number(r.checked_until) + "]";
  switch (coverage) {
    case Coverage::kWindow:
      return "the tail is unbounded (no verified constant_after or periodic tail): y_ref'/y_ref "
             "stays in the class on " +
             window + " but nothing is known after it, so membership in Y for all t is not proven";
    case Coverage::kSampled:
      return "y_ref has no interval enclosure (a callable): y_ref'/y_ref stays in the class at " +
             std::to_string(samples) + " samples of " + window +
             " (local extrema refined), but a value between samples is not seen, so membership "
             "in Y is not proven";
    default:
      return "interval branch and bound on the formula tree did not decide the class within " +
             std::to_string(r.boxes) + " boxes: sup y_ref'/y_ref in " +
             bracket_text(r.sup_bracket) + ", inf in " + bracket_text(r.inf_bracket) +
             ", limits (" + significant(r.limit_lower) + ", " + significant(r.limit_upper) +
             "); no violation was found, so membership in Y is not proven";
  }
}

// in_class / proven / checked_window / reason, from what was covered and what was found.
void settle_proof(ValidityReport& r, const std::string& smoothness_defect, Coverage coverage,
                  const Found& found, int samples) {
  const bool violated =
      !r.violations.empty() || !(found.sup < r.limit_upper) || !(found.inf > r.limit_lower);
  // The outer ends of the brackets: proven bounds (exact, or every cell enclosed), else
  // infinite, so that values reached between unresolved cells never count as a proof.
  const bool inside = r.sup_bracket.second < r.limit_upper && r.inf_bracket.first > r.limit_lower;
  const bool decidable = coverage == Coverage::kExact || coverage == Coverage::kEnclosed;
  r.in_class = false;
  if (!smoothness_defect.empty()) {
    r.proven = true;
    r.reason = "y_ref is not C1 (the class Y needs y_ref' continuous): " + smoothness_defect;
  } else if (violated) {
    r.proven = true;
    r.reason = "y_ref'/y_ref leaves the open interval (D* - D_max, D* - D_min)";
  } else if (!decidable || !inside) {
    r.proven = false;
    r.reason = not_proven_reason(r, coverage, samples);
  } else {
    r.proven = true;
    r.in_class = true;
  }
  r.checked_window = {0.0, r.proven ? kInfinity : r.checked_until};
}

// sup and inf of v' from the samples (each local extremum refined), replaced
// by the exact range or by the branch and bound's brackets where there are
// those, and the intervals where v' leaves the limits (the brackets' extreme
// points added to the samples).
Found sampled_range_and_violations(ValidityReport& r, const YieldReference& reference, double end,
                                   const ValidityOptions& options,
                                   const std::optional<std::pair<double, double>>& exact,
                                   const std::optional<LogDerivativeBounds>& bounds) {
  Sampled s = sample(reference, end, end > 0 ? options.samples : 0);
  auto [t_max, sup] = refined_extremum(reference, s, 1.0);
  auto [t_min, inf] = refined_extremum(reference, s, -1.0);
  std::vector<double> candidates{t_max, t_min};
  if (bounds) {
    candidates.insert(candidates.end(), {bounds->sup.at, bounds->inf.at});
    sup = std::max(sup, bounds->sup.lo);
    inf = std::min(inf, bounds->inf.hi);
  }
  Found found;
  found.sup = sup, found.inf = inf;
  r.sup_bracket = {sup, kInfinity};
  r.inf_bracket = {-kInfinity, inf};
  if (bounds) {
    r.sup_bracket = {sup, std::max(sup, bounds->sup.hi)};
    r.inf_bracket = {std::min(inf, bounds->inf.lo), inf};
    if (bounds->enclosed) sup = r.sup_bracket.second, inf = r.inf_bracket.first;
  }
  if (exact) {
    std::tie(inf, sup) = *exact;
    found.sup = sup, found.inf = inf;
    r.sup_bracket = {sup, sup};
    r.inf_bracket = {inf, inf};
  }
  r.sup_ratio = sup;
  r.inf_ratio = inf;
  auto outside = [&](double v) { return v >= r.limit_upper || v <= r.limit_lower; };
  auto violates = [&](double t) { return outside(checked_ratio(reference, t)); };
  std::vector<double> extra;
  for (double t : candidates) {
    if (violates(t) && std::find(extra.begin(), extra.end(), t) == extra.end()) extra.push_back(t);
  }
  if (end > 0) found.violations = violation_intervals(s, outside, violates, extra);
  return found;
}

// The constant tail adds v' = 0 after the switch time.
void include_zero(ValidityReport& r, Found& found) {
  r.sup_ratio = std::max(r.sup_ratio, 0.0), r.inf_ratio = std::min(r.inf_ratio, 0.0);
  found.sup = std::max(found.sup, 0.0), found.inf = std::min(found.inf, 0.0);
  r.sup_bracket = {std::max(r.sup_bracket.first, 0.0), std::max(r.sup_bracket.second, 0.0)};
  r.inf_bracket = {std::min(r.inf_bracket.first, 0.0), std::min(r.inf_bracket.second, 0.0)};
}

std::string method_text(Coverage coverage, const ValidityReport& r, int samples) {
  switch (coverage) {
    case Coverage::kExact:
      return "exact bounds of the reference";
    case Coverage::kEnclosed:
      return "interval branch and bound on the formula tree, " + std::to_string(r.boxes) + " boxes";
    default:
      return "sampled at " + std::to_string(samples) +
             " points with Brent refinement (not a proof)";
  }
}

}  // namespace

ValidityReport check_validity(const YieldReference& reference, double equilibrium_dilution,
                              double dilution_min, double dilution_max,
                              const ValidityOptions& options) {
  ValidityReport r;
  r.limit_lower = equilibrium_dilution - dilution_max;
  r.limit_upper = equilibrium_dilution - dilution_min;
  ReferenceTail tail = reference.tail();
  const bool structural = tail.kind != ReferenceTail::Kind::kUnbounded;
  double end = structural ? tail.time : std::max(tail.time, options.horizon_for_unbounded);
  if (tail.kind == ReferenceTail::Kind::kPeriodic && !(end > 0)) {
    throw InputError("reference", format_number(end), "a periodic reference needs a period > 0");
  }
  r.checked_until = end;
  const auto exact = reference.exact_log_derivative_range();
  const auto enclosure = exact || !structural ? nullptr : reference.log_derivative_enclosure();
  const Coverage coverage = exact        ? Coverage::kExact
                            : enclosure  ? Coverage::kEnclosed
                            : structural ? Coverage::kSampled
                                         : Coverage::kWindow;
  r.exhaustive = coverage != Coverage::kWindow;
  std::optional<LogDerivativeBounds> bounds;
  if (enclosure) {
    bounds = bound_log_derivative(*enclosure, 0.0, end, options.bounds);
    r.boxes = bounds->boxes;
  }
  const bool exactly_inside =
      exact && exact->first > r.limit_lower && exact->second < r.limit_upper;
  const int samples = std::max(options.samples, 16);
  Found found;
  if (exactly_inside) {  // no violation to locate: the exact range is the whole answer
    std::tie(r.inf_ratio, r.sup_ratio) = *exact;
    found.sup = r.sup_ratio, found.inf = r.inf_ratio;
    r.sup_bracket = {r.sup_ratio, r.sup_ratio};
    r.inf_bracket = {r.inf_ratio, r.inf_ratio};
  } else {
    found = sampled_range_and_violations(r, reference, end, options, exact, bounds);
  }
  const bool constant_tail = tail.kind == ReferenceTail::Kind::kConstantAfter;
  if (constant_tail) include_zero(r, found);
  r.violations = found.violations;
  r.margin_lower = r.limit_upper - r.sup_ratio;
  r.margin_upper = r.inf_ratio - r.limit_lower;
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
  settle_proof(r, reference.smoothness_defect(), coverage, found, samples);
  r.method = method_text(coverage, r, samples);
  r.message = describe(r);
  if (open_end) r.message += " (still violated at the end of the checked interval)";
  if (periodic && !r.violations.empty()) r.message += " (repeats every period)";
  return r;
}

}  // namespace yieldtrack
