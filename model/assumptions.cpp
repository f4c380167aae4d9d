// The standing assumptions A1, A2, B1 and B3, checked with numbers.
//
// B3: f(sigma, lambda) = int_0^A e^{sigma a} |k~(a) - lambda T(a)/m| da with
// T(a) = int_a^A k~ and m = int_0^A a k~. f is convex in lambda (|affine|)
// and increasing in sigma, so min_lambda f is the root of the slope
// f'(lambda) = -int e^{sigma a} sign(h) T/m, h = k~ - lambda T/m, found by
// Newton's method with f''(lambda) = sum over the sign changes c of h of
// 2 (e^{sigma c} T(c)/m)^2 / |d/da (e^{sigma a} h)(c)| (TOMS 748 where Newton
// does not settle), and sigma_max, the root of min_lambda f(sigma, .) = 1, by
// TOMS 748 after bracketing. |h| has kinks where h changes sign: on every
// panel the sign changes of h's Legendre interpolant are located and the
// integral is split there, so f is accurate to near machine precision.
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/function_bounds.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {

namespace {

// The points of panel `panel` where h changes sign (its interpolant's roots
// between consecutive nodes and the panel ends, where it is `at_lo` and
// `at_hi`), in increasing order.
std::vector<double> sign_changes(const PanelInterpolant& h, const QuadratureRule& rule, int panel,
                                 const Eigen::VectorXd& node_values, double at_lo, double at_hi) {
  const int n = rule.points;
  const double lo = rule.edges[panel], hi = rule.edges[panel + 1];
  std::vector<double> cuts;
  double x0 = lo, v0 = at_lo;
  for (int i = 0; i <= n; ++i) {
    const double x1 = i < n ? rule.nodes[panel * n + i] : hi;
    const double v1 = i < n ? node_values[panel * n + i] : at_hi;
    if ((v0 < 0 && v1 > 0) || (v0 > 0 && v1 < 0)) {
      std::uintmax_t iterations = 100;
      auto [r0, r1] = boost::math::tools::toms748_solve(
          [&](double a) { return h(a); }, x0, x1, v0, v1,
          boost::math::tools::eps_tolerance<double>(50), iterations);
      cuts.push_back(0.5 * (r0 + r1));
    }
    x0 = x1, v0 = v1;
  }
  return cuts;
}

// The weighted B3 integrand pieces e^{sigma a} k~ and e^{sigma a} T/m, and
// f(lambda) = int |k~_s - lambda T_s| with its slope
// f'(lambda) = -int sign(k~_s - lambda T_s) T_s (f is convex in lambda).
class B3Integral {
 public:
  struct Value {
    double value, slope, curvature;  // f, f' and f'' in lambda
  };

  B3Integral(const Equilibrium& e, double sigma)
      : rule_(e.rule()),
        weight_((sigma * e.rule().nodes.array()).exp()),
        kernel_(weight_ * e.kernel_at_nodes().array()),
        tail_(weight_ * e.kernel_tail_at_nodes().array() / e.mean_age()),
        kernel_interpolant_(rule_, kernel_.matrix()),
        tail_interpolant_(rule_, tail_.matrix()) {
    // Both interpolants at the ends of each panel (h there is kernel - lambda tail),
    // and the panel's integral of the tail: neither depends on lambda.
    const int n = rule_.points;
    for (int j = 0; j < rule_.panel_count(); ++j)
      ends_.push_back({kernel_interpolant_.panel_start(j), kernel_interpolant_.panel_end(j),
                       tail_interpolant_.panel_start(j), tail_interpolant_.panel_end(j),
                       rule_.weights.segment(j * n, n).dot(tail_.matrix().segment(j * n, n))});
  }

  double operator()(double lambda) const { return evaluate(lambda).value; }

  // |h| is integrated piece by piece between its sign changes.
  Value evaluate(double lambda) const {
    const Eigen::VectorXd h = (kernel_ - lambda * tail_).matrix();
    const PanelInterpolant hi =
        PanelInterpolant::linear_combination(1.0, kernel_interpolant_, -lambda, tail_interpolant_);
    const int n = rule_.points;
    Value total{0.0, 0.0, 0.0};
    for (int j = 0; j < rule_.panel_count(); ++j) {
      const Ends& e = ends_[j];
      const std::vector<double> cuts = sign_changes(
          hi, rule_, j, h, e.kernel_lo - lambda * e.tail_lo, e.kernel_hi - lambda * e.tail_hi);
      if (cuts.empty()) {
        const double piece = rule_.weights.segment(j * n, n).dot(h.segment(j * n, n));
        total.value += std::abs(piece);
        total.slope -= piece < 0 ? -e.tail_integral : e.tail_integral;
        continue;
      }
      double previous = 0.0, previous_tail = 0.0;
      for (std::size_t k = 0; k <= cuts.size(); ++k) {
        const double x = k < cuts.size() ? cuts[k] : rule_.edges[j + 1];
        const double current = hi.panel_integral(j, x);
        const double current_tail = tail_interpolant_.panel_integral(j, x);
        const double piece = current - previous, tail = current_tail - previous_tail;
        total.value += std::abs(piece);
        total.slope -= piece < 0 ? -tail : tail;
        previous = current, previous_tail = current_tail;
        if (k < cuts.size()) {
          const double tail_at_cut = tail_interpolant_(x);
          total.curvature += 2 * tail_at_cut * tail_at_cut / std::abs(hi.derivative(x));
        }
      }
    }
    return total;
  }

  // f(0) = int e^{sigma a} k~ and the slope int e^{sigma a} T/m bound the minimiser.
  double upper_lambda() const {
    return 2.0 * rule_.integrate(kernel_.matrix()) / rule_.integrate(tail_.matrix()) + 1e-12;
  }

 private:
  struct Ends {
    double kernel_lo, kernel_hi, tail_lo, tail_hi, tail_integral;
  };
  const QuadratureRule& rule_;
  Eigen::ArrayXd weight_, kernel_, tail_;
  PanelInterpolant kernel_interpolant_, tail_interpolant_;
  std::vector<Ends> ends_;
};

// The minimiser of the convex f by Newton's method on its slope from `guess`,
// each step kept inside (lo, hi), the nearest points where the slope was seen
// < 0 and > 0 (bisection where a step would leave it). A step shorter than
// half the tolerance is taken twice as long, to land past the minimiser. Ends
// when two such points are within `tolerance` (relative) of each other: the
// slope being monotone, the minimiser lies between them; the one with the
// smaller value is returned. nullopt after 16 evaluations.
std::optional<B3Minimum> newton_minimum(const B3Integral& f, double guess, double upper,
                                        double tolerance) {
  double lo = 0.0, hi = upper;
  std::optional<B3Minimum> below, above;  // the last points with slope < 0 and > 0
  double x = guess > 0 && guess < upper ? guess : 0.5 * upper;
  for (int evaluation = 0; evaluation < 16; ++evaluation) {
    const B3Integral::Value v = f.evaluate(x);
    if (v.slope == 0) return B3Minimum{x, v.value};
    if (v.slope < 0) lo = x, below = B3Minimum{x, v.value};
    if (v.slope > 0) hi = x, above = B3Minimum{x, v.value};
    if (below && above && hi - lo <= tolerance * hi)
      return below->value <= above->value ? *below : *above;
    double step = v.curvature > 0 ? -v.slope / v.curvature : 0.0;
    if (2 * std::abs(step) <= tolerance * x) step *= 2;
    x = x + step > lo && x + step < hi ? x + step : 0.5 * (lo + hi);
  }
  return std::nullopt;
}

// The minimiser of the convex f over [lo, hi]: the root of its slope (TOMS 748),
// or Brent's method on f where the slope does not change sign in the bracket.
B3Minimum bracketed_minimum(const B3Integral& f, double lo, const B3Integral::Value& at_lo,
                            double hi, const B3Integral::Value& at_hi, int bits) {
  std::uintmax_t iterations = 200;
  if (at_lo.slope < 0 && at_hi.slope > 0) {
    auto [a, b] = boost::math::tools::toms748_solve(
        [&](double l) { return f.evaluate(l).slope; }, lo, hi, at_lo.slope, at_hi.slope,
        boost::math::tools::eps_tolerance<double>(bits), iterations);
    const double lambda = 0.5 * (a + b);
    return {lambda, f(lambda)};
  }
  auto [lambda, value] = boost::math::tools::brent_find_minima([&](double l) { return f(l); }, lo,
                                                               hi, bits, iterations);
  return {lambda, value};
}

// The minimiser over [0, upper] to `bits` bits: Newton from `guess`, else
// TOMS 748 in a bracket around it, widened fourfold (from `half_width`) until
// the slope changes sign inside it (or it reaches [0, upper]).
B3Minimum minimise(const B3Integral& f, double upper, double guess, double half_width, int bits) {
  if (auto m = newton_minimum(f, guess, upper, std::ldexp(1.0, -bits))) return *m;
  if (!(guess > 0 && guess < upper)) guess = 0.5 * upper, half_width = guess;
  double lo = std::max(0.0, guess - half_width), hi = std::min(upper, guess + half_width);
  B3Integral::Value at_lo = f.evaluate(lo), at_hi = f.evaluate(hi);
  for (int widening = 0; widening < 12; ++widening) {
    const bool lo_ok = at_lo.slope < 0 || lo == 0.0, hi_ok = at_hi.slope > 0 || hi == upper;
    if (lo_ok && hi_ok) break;
    half_width *= 4;
    if (!lo_ok) lo = std::max(0.0, guess - half_width), at_lo = f.evaluate(lo);
    if (!hi_ok) hi = std::min(upper, guess + half_width), at_hi = f.evaluate(hi);
  }
  return bracketed_minimum(f, lo, at_lo, hi, at_hi, bits);
}

constexpr int kLambdaBits = std::numeric_limits<double>::digits / 2;

B3Minimum minimise_over_lambda(const Equilibrium& e, double sigma, double guess = 0.0,
                               double half_width = 0.0) {
  const B3Integral f(e, sigma);
  return minimise(f, f.upper_lambda(), guess, half_width, kLambdaBits);
}

// A value of f that breaks f >= 0 on [0, A] (negative or not finite), or "".
std::string sign_violation(const MinimumBound& m, const std::string& name) {
  const std::string at = " at a = " + significant(m.where);
  if (!m.finite) return name + " = " + significant(m.value) + at + " is not finite";
  if (m.value < 0) return name + " = " + significant(m.value) + " < 0" + at;
  return "";
}

// Why f >= 0 is not proven although no value breaks it, or "".
std::string sign_unproven(const MinimumBound& m, const std::string& name, int samples) {
  if (!m.proven)
    return name + " is a callable: no enclosure, checked at " + std::to_string(samples) +
           " ages and its breakpoints only";
  if (!m.nonnegative())
    return name + " >= 0: interval arithmetic bounds it below by " + significant(m.lower) +
           " only (least value found " + significant(m.value) + " at a = " + significant(m.where) +
           ")";
  return "";
}

}  // namespace

double b3_integral(const Equilibrium& equilibrium, double lambda, double sigma) {
  return B3Integral(equilibrium, sigma)(lambda);
}

B3Minimum minimise_b3(const Equilibrium& equilibrium, double sigma) {
  // The integral of |k~ - lambda tail/mean| exceeds lambda - 1 >= 1 for
  // lambda >= 2 (both functions integrate to 1 and lambda).
  return minimise(B3Integral(equilibrium, sigma), 2.0, 1.0, 1.0, 40);
}

AssumptionCheck check_a1(const AgeModel& model) {
  const double A = model.age_max;
  std::vector<std::string> problems, facts, unproven;
  const QuadratureRule rule = gauss_legendre_rule(0.0, A, 16, 20, breakpoints(model));
  struct Item {
    const AgeFunction* f;
    const char* name;
    bool needs_integral;
  };
  const MinimumOptions options;
  for (const Item& item :
       {Item{&model.mortality, "mu(a)", false}, Item{&model.birth_kernel, "k(a)", true},
        Item{&model.output_weight, "p(a)", true}}) {
    const MinimumBound minimum = bound_minimum(*item.f, 0.0, A, options);
    if (const std::string violation = sign_violation(minimum, item.name); !violation.empty()) {
      problems.push_back(violation);
      if (!minimum.finite) continue;
    } else if (const std::string why = sign_unproven(minimum, item.name, options.samples);
               !why.empty()) {
      unproven.push_back(why);
    }
    if (item.needs_integral) {
      Eigen::VectorXd values(rule.nodes.size());
      item.f->evaluate(std::span(rule.nodes.data(), rule.nodes.size()),
                       std::span(values.data(), values.size()));
      const double integral = rule.integrate(values);
      facts.push_back(std::string("int ") + item.name + " = " + significant(integral));
      // Exactly 0 on every node while positive somewhere: the nodes miss where f lives.
      const auto unseen = integral != 0 ? std::nullopt : unresolved_positive_age(*item.f, A);
      if (unseen)
        problems.push_back(std::string("int ") + item.name + " da = " + significant(integral) +
                           " on 16 quadrature panels of width " + significant(A / 16) +
                           " but it is " + significant((*item.f)(*unseen)) +
                           " > 0 at a = " + significant(*unseen) +
                           ": the age axis is far longer than where the function lives; set "
                           "age_max to the oldest age that matters");
      else if (!(integral > 0))
        problems.push_back(std::string("int ") + item.name + " da = " + significant(integral) +
                           " is not > 0");
    }
    facts.push_back(std::string("min ") + item.name + " = " + significant(minimum.value));
  }
  AssumptionCheck check;
  check.ok = problems.empty();
  check.proven = check.ok && unproven.empty();
  const auto joined = [](const std::vector<std::string>& items) {
    std::string list;
    for (const auto& s : items) list += (list.empty() ? "" : "; ") + s;
    return list;
  };
  const std::string claim = "k, p >= 0 with positive integral, mu >= 0";
  if (check.proven)
    check.message =
        "A1 holds: " + claim + ", the signs proven by interval arithmetic (" + joined(facts) + ")";
  else if (check.ok)
    check.message = "A1 not proven: " + joined(unproven) + "; no value found breaks " + claim +
                    " (" + joined(facts) + ")";
  else
    check.message = "A1 fails: " + joined(problems) + " (needs " + claim + " on [0, A])";
  return check;
}

AssumptionCheck check_a2(const AgeModel& model) {
  return check_a2(model.dilution_min, model.dilution_max);
}

AssumptionCheck check_a2(double dilution_min, double dilution_max) {
  AssumptionCheck check;
  const std::string bounds =
      "[D_min, D_max] = [" + significant(dilution_min) + ", " + significant(dilution_max) + "]";
  check.ok = dilution_min >= 0 && dilution_min < dilution_max && std::isfinite(dilution_max);
  check.message = check.ok ? "A2 holds: " + bounds + " with 0 <= D_min < D_max"
                           : "A2 fails: " + bounds + " (needs 0 <= D_min < D_max)";
  return check;
}

AssumptionCheck check_b1(const AgeModel& model, double equilibrium_dilution) {
  return check_b1(model.dilution_min, model.dilution_max, equilibrium_dilution);
}

AssumptionCheck check_b1(double dilution_min, double dilution_max, double equilibrium_dilution) {
  AssumptionCheck check;
  check.ok = dilution_min < equilibrium_dilution && equilibrium_dilution < dilution_max;
  const std::string where = "D* = " + significant(equilibrium_dilution) +
                            (check.ok ? " is" : " is not") + " inside (D_min, D_max) = (" +
                            significant(dilution_min) + ", " + significant(dilution_max) + ")";
  check.message = check.ok ? "B1 holds: " + where
                           : "B1 fails: " + where +
                                 "; widen dilution_bounds or change the model (the equilibrium "
                                 "must be reachable by the input)";
  return check;
}

// B3 is strict (< 1) and the integral is computed to about 1e-13: a value
// within kB3Resolution of 1 does not show it (a kernel so concentrated that
// lambda -> 0 is best has exactly int k~ = 1).
constexpr double kB3Resolution = 1e-12;

B3Check check_b3(const Equilibrium& equilibrium) {
  B3Check check;
  const B3Minimum at_zero = minimise_over_lambda(equilibrium, 0.0);
  check.lambda = at_zero.lambda;
  check.value = at_zero.value;
  check.ok = at_zero.value < 1.0 - kB3Resolution;
  // sigma_max: root of g(sigma) = min_lambda f(sigma, lambda) - 1, g increasing.
  // Every minimum found is kept: sigma_max is one of the points evaluated.
  std::vector<std::pair<double, B3Minimum>> evaluated{{0.0, at_zero}};
  // The minimiser moves smoothly with sigma: each search starts from the line
  // through the minimisers at the two nearest sigma evaluated (the nearest
  // one's where only one is), TOMS 748's fallback bracket as wide as their
  // difference (at least 1e-3 of lambda).
  auto g = [&](double sigma) {
    auto by_distance = evaluated;
    std::sort(by_distance.begin(), by_distance.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.first - sigma) < std::abs(b.first - sigma);
    });
    const auto& [s1, m1] = by_distance[0];
    double guess = m1.lambda, change = guess;
    if (by_distance.size() > 1) {
      const auto& [s2, m2] = by_distance[1];
      change = std::abs(m2.lambda - m1.lambda);
      guess += (sigma - s1) * (m2.lambda - m1.lambda) / (s2 - s1);
    }
    evaluated.emplace_back(
        sigma, minimise_over_lambda(equilibrium, sigma, guess, std::max(change, 1e-3 * m1.lambda)));
    return evaluated.back().second.value - (1.0 - kB3Resolution);
  };
  const double cap = 600.0 / equilibrium.model().age_max;
  double lo = 0.0, hi = 0.0, g_lo = at_zero.value - (1.0 - kB3Resolution), g_hi = g_lo;
  if (g_lo < 0) {
    for (hi = 0.25; (g_hi = g(hi)) < 0; lo = hi, g_lo = g_hi, hi *= 2)
      if (hi > cap)
        throw NumericalError("B3: the weighted integral stays below 1 up to sigma = " +
                             significant(hi));
  } else {
    for (lo = -0.25; (g_lo = g(lo)) >= 0; hi = lo, g_hi = g_lo, lo *= 2)
      if (lo < -cap)
        throw NumericalError("B3: the weighted integral stays above 1 down to sigma = " +
                             significant(lo));
  }
  if (g_hi == 0.0) {
    check.sigma_max = hi;
  } else {
    std::uintmax_t iterations = 100;
    // [a, b] brackets the root: g(a) < 0 (the weighted integral < 1 at a) <= g(b).
    check.sigma_max =
        boost::math::tools::toms748_solve(g, lo, hi, g_lo, g_hi,
                                          boost::math::tools::eps_tolerance<double>(40), iterations)
            .first;
  }
  const auto at = std::find_if(evaluated.begin(), evaluated.end(),
                               [&](const auto& e) { return e.first == check.sigma_max; });
  check.lambda_at_sigma_max = at != evaluated.end()
                                  ? at->second.lambda
                                  : minimise_over_lambda(equilibrium, check.sigma_max).lambda;
  const std::string found =
      "min over lambda of int |k~ - lambda tail/mean| = " + significant(check.value) +
      " at lambda = " + significant(check.lambda);
  const std::string weighted = "the weighted form int e^{sigma a}|...| < 1 holds for sigma < " +
                               significant(check.sigma_max) +
                               " (lambda = " + significant(check.lambda_at_sigma_max) +
                               " at sigma_max)";
  check.message = check.ok ? "B3 holds: " + found + " < 1; " + weighted
                           : "B3 fails: " + found +
                                 " >= 1 - 1e-12 (1 to the quadrature's "
                                 "accuracy); " +
                                 weighted + "; the certificate of Theorem 1 needs sigma > 0";
  return check;
}

}  // namespace yieldtrack
