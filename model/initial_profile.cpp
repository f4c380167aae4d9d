// Assumption A3 for an initial profile, and make_compatible().
//
// make_compatible(x0), for x0 > 0 on [0, A]:
//   x_c(a) = c x0(a) (1 + beta phi(a)),  phi(a) = (1 - (a/eps)^2)^4 on [0, eps), 0 after,
// a smooth bump (C^3, phi(0) = 1, 0 <= phi <= 1). Compatibility
// x_c(0) = <k, x_c> is linear in beta:
//   beta = (<k, x0> - x0(0)) / (x0(0) - <k, x0 phi>),
// and then 1 + beta = <k, x0 (1 - phi)> / (x0(0) - <k, x0 phi>).
// eps is halved from A/4 until <k, x0 phi> <= x0(0)/2, so the denominator is
// positive; <k, x0 (1 - phi)> > 0 whenever k x0 > 0 somewhere beyond eps
// (required, else InputError). Hence 1 + beta > 0 and
//   1 + beta phi >= min(1, 1 + beta) > 0,
// so x_c > 0 wherever x0 > 0. Finally c = <p, x0> / <p, x0 (1 + beta phi)> > 0
// keeps the output <p, x_c> = <p, x0>. x_c = x0 when x0 is already compatible,
// and x_c differs from x0 only on [0, eps).
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/function_bounds.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {

namespace {

std::string short_number(double value) { return significant(value, 4); }

// A rule on [0, A] with panel edges at the model's and the profile's breakpoints.
QuadratureRule profile_rule(const Equilibrium& e, std::vector<double> b) {
  const std::vector<double> model_points = breakpoints(e.model());
  b.insert(b.end(), model_points.begin(), model_points.end());
  return gauss_legendre_rule(0.0, e.model().age_max, 16, 20, b);
}

double inner(const QuadratureRule& rule, const AgeFunction& f,
             const std::function<double(double)>& g) {
  const std::vector<double> values = f.evaluate(std::span(rule.nodes.data(), rule.nodes.size()));
  double sum = 0.0;
  for (Eigen::Index i = 0; i < rule.nodes.size(); ++i)
    sum += rule.weights[i] * values[i] * g(rule.nodes[i]);
  return sum;
}

double bump(double a, double width) {
  if (a >= width) return 0.0;
  const double t = a / width, u = 1.0 - t * t;
  return u * u * u * u;
}

// phi on [from, to] (from <= to, from >= 0), by interval arithmetic: on
// [0, width] phi = (1 - (a/width)^2)^4 falls from 1 to 0, after it phi = 0.
Interval bump_enclosure(double from, double to, double width) {
  if (from >= width) return Interval::point(0.0);
  const Interval t = Interval{from, std::min(to, width), true} / Interval::point(width);
  const Interval u = pow(Interval::point(1.0) - pow(t, Interval::point(2)), Interval::point(4));
  return to > width ? hull(u, Interval::point(0.0)) : u;
}

struct ProfileMinimum {
  double value, where;
  double negative_from = 0, negative_to = 0;  // first and last grid point with x0 < 0
};

// Minimum of x0 on a fine grid (plus breakpoints), refined by Brent's method;
// InputError where x0 is not finite on that grid (which includes a = 0 and A).
ProfileMinimum minimum_of(const AgeFunction& x0, double age_max) {
  const int n = 2000;
  std::vector<double> grid = x0.breakpoints(0.0, age_max);
  for (int i = 0; i <= n; ++i) grid.push_back(age_max * i / n);
  std::erase_if(grid, [&](double a) { return a < 0 || a > age_max; });
  std::sort(grid.begin(), grid.end());
  ProfileMinimum m{std::numeric_limits<double>::infinity(), 0.0};
  bool negative = false;
  std::size_t best = 0;
  const std::vector<double> values = x0.evaluate(grid);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double v = values[i];
    if (!std::isfinite(v)) throw not_finite_on_ages("initial_profile", v, grid[i], age_max);
    if (v < m.value) m.value = v, m.where = grid[i], best = i;
    if (v < 0) {
      if (!negative) m.negative_from = grid[i];
      m.negative_to = grid[i], negative = true;
    }
  }
  const double lo = grid[best > 0 ? best - 1 : 0], hi = grid[std::min(best + 1, grid.size() - 1)];
  if (hi > lo) {
    std::uintmax_t iterations = 100;
    auto [a, v] = boost::math::tools::brent_find_minima([&](double x) { return x0(x); }, lo, hi, 40,
                                                        iterations);
    if (v < m.value) m.value = v, m.where = a;
  }
  return m;
}

// x0 > 0 on [0, A]: proven by bound_minimum() (then `m` holds its least
// value), or, where that cannot prove it, the sampled minimum with the range
// where x0 < 0. A profile without enclosure is sampled once, by minimum_of()
// (bound_minimum() would only sample the same grid first). Throws where x0 is
// not finite.
ProfileMinimum positivity(const AgeFunction& x0, double age_max, bool& proven) {
  proven = false;
  std::optional<MinimumBound> bound;
  if (x0.enclose(0.0, age_max)) {
    bound = bound_minimum(x0, 0.0, age_max);
    if (!bound->finite)
      throw not_finite_on_ages("initial_profile", bound->value, bound->where, age_max);
    proven = bound->proven && bound->positive();
    if (proven) return {bound->value, bound->where};
  }
  ProfileMinimum sampled = minimum_of(x0, age_max);
  if (bound && bound->value < sampled.value)
    sampled.value = bound->value, sampled.where = bound->where;
  return sampled;
}

}  // namespace

A3Check check_a3(const Equilibrium& equilibrium, const AgeFunction& x0, double tolerance) {
  const AgeModel& model = equilibrium.model();
  const QuadratureRule rule = profile_rule(equilibrium, x0.breakpoints(0.0, model.age_max));
  A3Check check;
  const ProfileMinimum m = positivity(x0, model.age_max, check.proven);
  check.minimum = m.value;
  check.argmin = m.where;
  check.boundary_value = x0(0.0);
  check.birth_integral = inner(rule, x0, [&](double a) { return model.birth_kernel(a); });
  check.output = inner(rule, x0, [&](double a) { return model.output_weight(a); });
  const bool positive = m.value > 0;
  const bool compatible =
      std::abs(check.boundary_value - check.birth_integral) <=
      tolerance * std::max(std::abs(check.boundary_value), std::abs(check.birth_integral));
  check.ok = positive && compatible;
  std::string message = !check.ok ? "A3 fails: " : check.proven ? "A3 holds: " : "A3 not proven: ";
  if (positive) {
    message += "x0 > 0 on [0, " + short_number(model.age_max) + "]" +
               (check.proven ? ", proven by interval arithmetic"
                             : " at the " + std::to_string(MinimumOptions{}.samples) +
                                   " sampled ages, not between them (x0 has no enclosure)") +
               " (minimum " + short_number(m.value) + " at a = " + short_number(m.where) + "); ";
  } else {
    message += "x0 is not positive: x0 < 0 on about [" + short_number(m.negative_from) + ", " +
               short_number(m.negative_to) + "], minimum " + short_number(m.value) +
               " at a = " + short_number(m.where) + "; ";
  }
  if (compatible) {
    message += "x0(0) = " + short_number(check.boundary_value) +
               " equals <k, x0> = " + short_number(check.birth_integral) + " (BC)";
  } else {
    message += "<k, x0> = " + short_number(check.birth_integral) +
               " differs from x0(0) = " + short_number(check.boundary_value) +
               ", so x0 is not compatible with (BC) x(0,t) = <k, x[t]>";
  }
  if (!check.ok)
    message += positive ? "; make_compatible (analyze-model: --make-compatible) gives a compatible "
                          "profile with the same <p, x0>"
                        : "; use a profile that is positive on [0, A]; make_compatible "
                          "(analyze-model: --make-compatible) then fixes x0(0) = <k, x0> keeping "
                          "<p, x0>";
  check.message = message;
  return check;
}

AgeFunction make_compatible(const Equilibrium& equilibrium, const AgeFunction& x0) {
  const AgeModel& model = equilibrium.model();
  const ProfileMinimum m = minimum_of(x0, model.age_max);
  if (!(m.value > 0))
    throw InputError("initial_profile", x0.description(),
                     "make_compatible needs x0 > 0 on [0, A]; minimum " + short_number(m.value) +
                         " at a = " + short_number(m.where));
  const double x00 = x0(0.0);
  auto k = [&](double a) { return model.birth_kernel(a); };
  double width = model.age_max / 4, kx0_bump = 0;
  QuadratureRule rule;
  for (int halving = 0; halving < 40; ++halving, width /= 2) {
    std::vector<double> breakpoints = x0.breakpoints(0.0, model.age_max);
    breakpoints.push_back(width);
    rule = profile_rule(equilibrium, breakpoints);
    kx0_bump = inner(rule, x0, [&](double a) { return k(a) * bump(a, width); });
    if (kx0_bump <= 0.5 * x00) break;
  }
  const double kx0 = inner(rule, x0, k);
  const double rest = kx0 - kx0_bump;  // <k, x0 (1 - phi)>
  if (!(kx0_bump <= 0.5 * x00) || !(rest > 0))
    throw InputError("initial_profile", x0.description(),
                     "make_compatible needs k x0 > 0 somewhere away from a = 0; found <k, x0> = " +
                         short_number(kx0));
  const double beta = (kx0 - x00) / (x00 - kx0_bump);
  auto p = [&](double a) { return model.output_weight(a); };
  const double px0 = inner(rule, x0, p);
  const double px0_bump = inner(rule, x0, [&](double a) { return p(a) * bump(a, width); });
  const double scale = px0 / (px0 + beta * px0_bump);
  std::vector<double> breakpoints = x0.breakpoints(0.0, model.age_max);
  breakpoints.push_back(width);
  char description[160];
  std::snprintf(description, sizeof description,
                " made compatible: c (1 + beta phi), c = %.6g, "
                "beta = %.6g, eps = %.6g",
                scale, beta, width);
  auto enclosure = [x0, scale, beta, width](double from, double to) -> std::optional<Interval> {
    const std::optional<Interval> x = x0.enclose(from, to);
    if (!x) return std::nullopt;
    const Interval one = Interval::point(1.0);
    return Interval::point(scale) * *x *
           (one + Interval::point(beta) * bump_enclosure(from, to, width));
  };
  return AgeFunction::callable(
      [x0, scale, beta, width](double a) { return scale * x0(a) * (1.0 + beta * bump(a, width)); },
      x0.description() + description, breakpoints, enclosure);
}

}  // namespace yieldtrack
