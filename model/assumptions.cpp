// The standing assumptions A1, A2, B1 and B3, checked with numbers.
//
// B3: f(sigma, lambda) = int_0^A e^{sigma a} |k~(a) - lambda T(a)/m| da with
// T(a) = int_a^A k~ and m = int_0^A a k~. f is convex in lambda (|affine|)
// and increasing in sigma, so min_lambda f is the root of the slope
// f'(lambda) = -int e^{sigma a} sign(k~ - lambda T/m) T/m (TOMS 748), and
// sigma_max, the root of min_lambda f(sigma, .) = 1, by TOMS 748 after
// bracketing. |h| has kinks where h = k~ - lambda T/m changes sign: on every
// panel the sign changes of h's Legendre interpolant are located and the
// integral is split there, so f is accurate to near machine precision.
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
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
    double value, slope;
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
    Value total{0.0, 0.0};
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

// The minimiser of the convex f over [lo, hi]: the root of its slope (TOMS 748),
// or Brent's method on f where the slope does not change sign in the bracket.
B3Minimum minimise(const B3Integral& f, double lo, const B3Integral::Value& at_lo, double hi,
                   const B3Integral::Value& at_hi, int bits) {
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

B3Minimum minimise(const B3Integral& f, double lo, double hi, int bits) {
  return minimise(f, lo, f.evaluate(lo), hi, f.evaluate(hi), bits);
}

B3Minimum minimise_over_lambda(const Equilibrium& e, double sigma) {
  const B3Integral f(e, sigma);
  return minimise(f, 0.0, f.upper_lambda(), std::numeric_limits<double>::digits / 2);
}

// The same minimum from a bracket around `guess` (the minimiser at a nearby
// sigma): the slope f' changes sign inside it, so TOMS 748 starts close to the
// root; it is widened fourfold until it does (or reaches [0, upper]).
B3Minimum minimise_over_lambda_near(const Equilibrium& e, double sigma, double guess,
                                    double half_width) {
  constexpr int kBits = std::numeric_limits<double>::digits / 2;
  const B3Integral f(e, sigma);
  const double upper = f.upper_lambda();
  if (!(guess > 0 && guess < upper)) return minimise(f, 0.0, upper, kBits);
  double lo = std::max(0.0, guess - half_width), hi = std::min(upper, guess + half_width);
  B3Integral::Value at_lo = f.evaluate(lo), at_hi = f.evaluate(hi);
  for (int widening = 0; widening < 12; ++widening) {
    const bool lo_ok = at_lo.slope < 0 || lo == 0.0, hi_ok = at_hi.slope > 0 || hi == upper;
    if (lo_ok && hi_ok) break;
    half_width *= 4;
    if (!lo_ok) lo = std::max(0.0, guess - half_width), at_lo = f.evaluate(lo);
    if (!hi_ok) hi = std::min(upper, guess + half_width), at_hi = f.evaluate(hi);
  }
  return minimise(f, lo, at_lo, hi, at_hi, kBits);
}

std::string where_negative(const AgeFunction& f, double age_max, const std::string& name,
                           double& minimum, double& argmin) {
  minimum = std::numeric_limits<double>::infinity(), argmin = 0;
  std::vector<double> grid = f.breakpoints();
  for (int i = 0; i <= 2000; ++i) grid.push_back(age_max * i / 2000.0);
  for (double a : grid) {
    if (a < 0 || a > age_max) continue;
    const double value = f(a);
    if (!std::isfinite(value)) {  // reported with its age, never hidden by the next sample
      minimum = value, argmin = a;
      return name + " = " + significant(value) + " at a = " + significant(a);
    }
    if (value < minimum) minimum = value, argmin = a;
  }
  if (minimum >= 0) return "";
  return name + " = " + significant(minimum) + " < 0 at a = " + significant(argmin);
}

}  // namespace

double b3_integral(const Equilibrium& equilibrium, double lambda, double sigma) {
  return B3Integral(equilibrium, sigma)(lambda);
}

B3Minimum minimise_b3(const Equilibrium& equilibrium, double sigma) {
  // The integral of |k~ - lambda tail/mean| exceeds lambda - 1 >= 1 for
  // lambda >= 2 (both functions integrate to 1 and lambda).
  return minimise(B3Integral(equilibrium, sigma), 0.0, 2.0, 40);
}

AssumptionCheck check_a1(const AgeModel& model) {
  const double A = model.age_max;
  std::vector<std::string> problems, facts;
  const QuadratureRule rule = gauss_legendre_rule(0.0, A, 16, 20, breakpoints(model));
  struct Item {
    const AgeFunction* f;
    const char* name;
    bool needs_integral;
  };
  for (const Item& item :
       {Item{&model.mortality, "mu(a)", false}, Item{&model.birth_kernel, "k(a)", true},
        Item{&model.output_weight, "p(a)", true}}) {
    double minimum, argmin;
    std::string negative = where_negative(*item.f, A, item.name, minimum, argmin);
    if (!std::isfinite(minimum)) {
      problems.push_back(negative + " is not finite");
      continue;
    }
    if (!negative.empty()) problems.push_back(negative);
    if (item.needs_integral) {
      double integral = 0.0;
      for (Eigen::Index i = 0; i < rule.nodes.size(); ++i)
        integral += rule.weights[i] * (*item.f)(rule.nodes[i]);
      facts.push_back(std::string("int ") + item.name + " = " + significant(integral));
      const auto unseen = integral > 0 ? std::nullopt : unresolved_positive_age(*item.f, A);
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
    facts.push_back(std::string("min ") + item.name + " = " + significant(minimum));
  }
  AssumptionCheck check;
  check.ok = problems.empty();
  std::string list;
  for (const auto& s : (check.ok ? facts : problems)) list += (list.empty() ? "" : "; ") + s;
  check.message = check.ok ? "A1 holds: k, p >= 0 with positive integral, mu >= 0 (" + list + ")"
                           : "A1 fails: " + list +
                                 " (needs k, p >= 0 with positive integral and mu >= 0 on [0, A])";
  return check;
}

AssumptionCheck check_a2(const AgeModel& model) {
  AssumptionCheck check;
  const std::string bounds = "[D_min, D_max] = [" + significant(model.dilution_min) + ", " +
                             significant(model.dilution_max) + "]";
  check.ok = model.dilution_min >= 0 && model.dilution_min < model.dilution_max;
  check.message = check.ok ? "A2 holds: " + bounds + " with 0 <= D_min < D_max"
                           : "A2 fails: " + bounds + " (needs 0 <= D_min < D_max)";
  return check;
}

AssumptionCheck check_b1(const AgeModel& model, double equilibrium_dilution) {
  AssumptionCheck check;
  check.ok = model.dilution_min < equilibrium_dilution && equilibrium_dilution < model.dilution_max;
  const std::string where = "D* = " + significant(equilibrium_dilution) +
                            (check.ok ? " is" : " is not") + " inside (D_min, D_max) = (" +
                            significant(model.dilution_min) + ", " +
                            significant(model.dilution_max) + ")";
  check.message = check.ok ? "B1 holds: " + where
                           : "B1 fails: " + where +
                                 "; widen dilution_bounds or change the model (the equilibrium "
                                 "must be reachable by the input)";
  return check;
}

B3Check check_b3(const Equilibrium& equilibrium) {
  B3Check check;
  const B3Minimum at_zero = minimise_over_lambda(equilibrium, 0.0);
  check.lambda = at_zero.lambda;
  check.value = at_zero.value;
  check.ok = at_zero.value < 1.0;
  // sigma_max: root of g(sigma) = min_lambda f(sigma, lambda) - 1, g increasing.
  // Every minimum found is kept: sigma_max is one of the points evaluated.
  std::vector<std::pair<double, B3Minimum>> evaluated{{0.0, at_zero}};
  // The minimiser moves smoothly with sigma: each search starts from the one
  // at the nearest sigma evaluated, in a bracket as wide as the change from
  // the next nearest (at least 1e-3 of lambda).
  auto g = [&](double sigma) {
    auto by_distance = evaluated;
    std::sort(by_distance.begin(), by_distance.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.first - sigma) < std::abs(b.first - sigma);
    });
    const double guess = by_distance[0].second.lambda;
    const double change =
        by_distance.size() > 1 ? std::abs(by_distance[1].second.lambda - guess) : guess;
    evaluated.emplace_back(sigma, minimise_over_lambda_near(equilibrium, sigma, guess,
                                                            std::max(change, 1e-3 * guess)));
    return evaluated.back().second.value - 1.0;
  };
  const double cap = 600.0 / equilibrium.model().age_max;
  double lo = 0.0, hi = 0.0, g_lo = at_zero.value - 1.0, g_hi = g_lo;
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
                           : "B3 fails: " + found + " >= 1; " + weighted +
                                 "; the certificate of Theorem 1 needs sigma > 0";
  return check;
}

}  // namespace yieldtrack
