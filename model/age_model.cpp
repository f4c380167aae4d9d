// Building the resolved model from the user's specification, with the
// optional calibration of one constant so that D* hits a target:
//   R(c) = int_0^A k_c(a) exp(-D_target a - int_0^a mu_c) da - 1 = 0   (LotkaSharpe)
// R is bracketed by geometric steps from the written value and solved with
// TOMS 748. D* = D_target exactly when R = 0, because the integral is
// strictly decreasing in D. During the search each formula is parsed once;
// a value of c recompiles only its tape (Expression::with_constants).
#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <yieldtrack/expr/parser.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {

namespace {

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// The model of `spec` with the functions mu, k, p given.
AgeModel assemble(const ModelSpec& spec, AgeFunction mortality, AgeFunction birth_kernel,
                  AgeFunction output_weight) {
  AgeModel model;
  model.age_max = spec.age_max;
  model.mortality = std::move(mortality);
  model.birth_kernel = std::move(birth_kernel);
  model.output_weight = std::move(output_weight);
  model.dilution_min = spec.dilution_min;
  model.dilution_max = spec.dilution_max;
  return model;
}

AgeModel resolve(const ModelSpec& spec, const Constants& constants) {
  AgeModel model = assemble(spec, make_function(spec.mortality, constants),
                            make_function(spec.birth_kernel, constants),
                            make_function(spec.output_weight, constants));
  model.constants = constants;
  return model;
}

void check_buildable(const ModelSpec& spec) {
  if (!std::isfinite(spec.age_max) || !(spec.age_max > 0))
    throw InputError(join(spec.path, "age_max"), format_number(spec.age_max),
                     "the maximum age A must be a finite number > 0");
  for (const FunctionSpec* f : {&spec.mortality, &spec.birth_kernel, &spec.output_weight})
    check_table_ages(*f, spec.age_max);
  if (!std::isfinite(spec.dilution_min) || !std::isfinite(spec.dilution_max))
    throw InputError(
        join(spec.path, "dilution_bounds"),
        "[" + format_number(spec.dilution_min) + ", " + format_number(spec.dilution_max) + "]",
        "dilution bounds must be finite numbers");
  for (const auto& [name, value] : spec.constants)
    if (!std::isfinite(value))
      throw InputError(join(spec.path, "constants." + name), format_number(value),
                       "constants must be finite numbers");
}

}  // namespace

void check_table_ages(const FunctionSpec& spec, double age_max) {
  for (std::size_t i = 0; i < spec.table_a.size(); ++i) {
    const double a = spec.table_a[i];
    if (!(a >= 0 && a <= age_max))
      throw InputError(spec.field + ".a[" + std::to_string(i) + "]", format_number(a),
                       "table ages must lie in [0, A] = [0, " + format_number(age_max) + "]");
  }
}

namespace {

// The model as a function of the calibrated constant c: each formula is
// parsed once (tables do not depend on c), and at(c) recompiles the tapes
// with that value.
class CalibrationFamily {
 public:
  CalibrationFamily(const ModelSpec& spec, const std::string& constant)
      : spec_(spec), constant_(constant) {
    for (const FunctionSpec* f : {&spec.mortality, &spec.birth_kernel, &spec.output_weight})
      functions_.push_back(make_function(*f, spec.constants));
  }

  AgeModel at(double value) const {
    std::vector<AgeFunction> f;
    for (const AgeFunction& g : functions_)
      f.push_back(g.tree() ? AgeFunction::expression(g.tree()->with_constants({{constant_, value}}))
                           : g);
    return assemble(spec_, f[0], f[1], f[2]);
  }

 private:
  const ModelSpec& spec_;
  std::string constant_;
  std::vector<AgeFunction> functions_;  // mu, k, p
};

// Solves for the calibrated constant; returns the constants with its value.
Constants calibrate(const ModelSpec& spec, const Calibration& calibration) {
  const std::string field = join(spec.path, "calibrate");
  auto it = spec.constants.find(calibration.constant);
  if (it == spec.constants.end())
    throw InputError(field + ".constant", "\"" + calibration.constant + "\"",
                     "the calibrated constant must be defined in \"constants\"");
  const double target = calibration.equilibrium_dilution;
  if (!std::isfinite(target))
    throw InputError(field + ".equilibrium_dilution", format_number(target),
                     "must be a finite number");
  Constants constants = spec.constants;
  CalibrationFamily family(spec, calibration.constant);
  // Each value's residual once: TOMS 748 evaluates the end points it returns.
  std::vector<std::pair<double, double>> evaluated;
  auto residual = [&](double value) {
    for (const auto& [x, r] : evaluated)
      if (x == value) return r;
    double r = lotka_sharpe_integral(family.at(value), target) - 1.0;
    if (!std::isfinite(r))
      throw InputError(field, calibration.constant + " = " + format_number(value),
                       "the Lotka-Sharpe integral is not finite for this value");
    evaluated.emplace_back(value, r);
    return r;
  };
  const double start = it->second != 0.0 ? it->second : 1.0;
  double lo = start, r_lo = residual(lo);
  if (r_lo == 0.0) {
    constants[calibration.constant] = lo;
    return constants;
  }
  double hi = lo, r_hi = r_lo;
  // Geometric search on both sides of the written value for a sign change.
  bool found = false;
  for (int step = 1; step <= 60 && !found; ++step) {
    for (double factor : {std::pow(2.0, step), std::pow(2.0, -step)}) {
      double value = start * factor, r = residual(value);
      if ((r < 0) != (r_lo < 0) || r == 0.0) {
        hi = value, r_hi = r, found = true;
        break;
      }
    }
  }
  if (!found)
    throw InputError(field, calibration.constant + " near " + format_number(start),
                     "no value of " + calibration.constant + " between " +
                         format_number(start * std::pow(2.0, -60)) + " and " +
                         format_number(start * std::pow(2.0, 60)) +
                         " gives D* = " + format_number(target));
  if (r_hi == 0.0) {
    constants[calibration.constant] = hi;
    return constants;
  }
  if (hi < lo) std::swap(lo, hi), std::swap(r_lo, r_hi);
  std::uintmax_t iterations = 200;
  auto [a, b] = boost::math::tools::toms748_solve(
      residual, lo, hi, r_lo, r_hi, boost::math::tools::eps_tolerance<double>(52), iterations);
  // Keep the endpoint with the smaller residual.
  double ra = residual(a), rb = residual(b);
  constants[calibration.constant] = std::abs(ra) <= std::abs(rb) ? a : b;
  return constants;
}

void require_finite_functions(const ModelSpec& spec, const AgeModel& model) {
  require_finite_on_ages(model.mortality, model.age_max, spec.mortality.field);
  require_finite_on_ages(model.birth_kernel, model.age_max, spec.birth_kernel.field);
  require_finite_on_ages(model.output_weight, model.age_max, spec.output_weight.field);
}

// A1: mu, k and p continuous on [0, A]; a proven jump of a formula is an input error.
void require_continuous_functions(const ModelSpec& spec, const AgeModel& model) {
  const std::pair<const AgeFunction*, const FunctionSpec*> functions[] = {
      {&model.mortality, &spec.mortality},
      {&model.birth_kernel, &spec.birth_kernel},
      {&model.output_weight, &spec.output_weight}};
  const char* symbols[] = {"mu", "k", "p"};
  for (int i = 0; i < 3; ++i) {
    const std::vector<Breakpoint> jumps = functions[i].first->jumps(0.0, model.age_max);
    if (jumps.empty()) continue;
    std::string ages;
    for (const Breakpoint& b : jumps) ages += (ages.empty() ? "" : ", ") + significant(b.at, 10);
    throw InputError(functions[i].second->field, "\"" + functions[i].first->description() + "\"",
                     "jumps at a = " + ages + "; A1 needs " + symbols[i] +
                         " continuous on [0, A] = [0, " + format_number(model.age_max) + "]");
  }
}

// f finite on [0, A], proven by enclosures on at most 16 cells (bounds within
// +-1e300, so that no computed value overflows either); false when that does
// not prove it (a callable, a pole, a loose enclosure).
bool proven_finite(const AgeFunction& f, double age_max) {
  std::vector<std::pair<double, double>> cells{{0.0, age_max}};
  for (int enclosures = 0; !cells.empty(); ++enclosures) {
    const auto [from, to] = cells.back();
    cells.pop_back();
    const std::optional<Interval> e = f.enclose(from, to);
    if (!e || enclosures == 16) return false;
    if (e->defined && std::abs(e->lo) < 1e300 && std::abs(e->hi) < 1e300) continue;
    const double middle = 0.5 * (from + to);
    cells.insert(cells.end(), {{from, middle}, {middle, to}});
  }
  return true;
}

EffectiveSupport support_of(const AgeModel& model, double dilution_min) {
  return effective_support(model.mortality, model.birth_kernel, model.output_weight, model.age_max,
                           dilution_min);
}

// The support after calibration: the calibrated functions' own on the written
// axis. Its end is at most the one calibrated on when the constant only scales
// k (or p); then that end stays (conditions (i) and (ii) of effective_support
// hold at every later age), with the calibrated model's proof.
EffectiveSupport calibrated_support(const AgeModel& model, const EffectiveSupport& used,
                                    const ModelSpec& spec) {
  AgeModel whole = model;
  whole.age_max = spec.age_max;
  EffectiveSupport own = support_of(whole, spec.dilution_min);
  if (!used.truncated || own.age_max > used.age_max) return own;
  own.age_max = used.age_max;
  return own;
}

}  // namespace

void require_finite_on_ages(const AgeFunction& f, double age_max, const std::string& field) {
  if (proven_finite(f, age_max)) return;
  constexpr int kSamples = 1024;
  std::vector<double> ages;
  for (int i = 0; i <= kSamples; ++i) ages.push_back(age_max * i / kSamples);
  for (double a : f.breakpoints(0.0, age_max)) ages.push_back(a);
  const std::vector<double> values = f.evaluate(ages);
  for (std::size_t i = 0; i < ages.size(); ++i)
    if (!std::isfinite(values[i])) throw not_finite_on_ages(field, values[i], ages[i], age_max);
}

InputError not_finite_on_ages(const std::string& field, double value, double a, double age_max) {
  return InputError(field, format_number(value) + " at a = " + format_number(a),
                    "must be a finite number at every age in [0, " + format_number(age_max) + "]");
}

std::optional<double> unresolved_positive_age(const AgeFunction& f, double age_max) {
  for (int j = 1; j <= 60; ++j) {
    const double a = std::ldexp(age_max, -j);
    if (f(a) > 0) return a;
  }
  return std::nullopt;
}

AgeFunction make_function(const FunctionSpec& spec, const Constants& constants,
                          const std::string& variable) {
  if (!spec.table_a.empty() || !spec.table_value.empty())
    return AgeFunction::table(spec.table_a, spec.table_value, spec.field);
  return AgeFunction::formula(spec.formula, constants, spec.field, variable);
}

std::vector<double> breakpoints(const AgeModel& model) {
  std::vector<double> points;
  for (const auto* f : {&model.mortality, &model.birth_kernel, &model.output_weight}) {
    const std::vector<double> own = f->breakpoints(0.0, model.age_max);
    points.insert(points.end(), own.begin(), own.end());
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

AgeModel build_model(const ModelSpec& spec) {
  check_buildable(spec);
  AgeModel written = resolve(spec, spec.constants);
  require_finite_functions(spec, written);
  require_continuous_functions(spec, written);
  EffectiveSupport support = support_of(written, spec.dilution_min);
  ModelSpec effective = spec;
  effective.age_max = support.age_max;
  AgeModel model = resolve(effective, spec.constants);
  if (spec.calibrate) {
    model = resolve(effective, calibrate(effective, *spec.calibrate));
    require_finite_functions(spec, model);
    support = calibrated_support(model, support, spec);
    if (support.age_max != effective.age_max) {  // the calibrated model lives on more ages
      effective.age_max = support.age_max;
      model = resolve(effective, calibrate(effective, *spec.calibrate));
    }
  }
  model.calibration = spec.calibrate;
  model.units = spec.units;
  model.support = support;
  return model;
}

}  // namespace yieldtrack
