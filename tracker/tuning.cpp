#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlopt.hpp>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/metrics.h>
#include <yieldtrack/tracker/scenario.h>
#include <yieldtrack/tracker/tuning.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {
namespace {

struct Search {
  const CertificateModel* model;
  const CertificateReference* reference;
  const TuningOptions* options;
  const GainObjective* simulated;
  CertificateOptions certificate;  // options.certificate without the trade-off table
  int evaluations = 0;
  double best = 0;
  ControllerGains best_gains;
  bool have_best = false;

  bool maximise() const { return options->objective == TuningOptions::Objective::kGuaranteed; }

  // The objective in its natural sign; invalid certificates give the worst value.
  double evaluate(const ControllerGains& g) const {
    Certificate c = compute_certificate(*model, *reference, g, certificate);
    if (maximise()) return options->use_supremum ? c.rate_supremum : c.rate;
    if (!c.valid) return HUGE_VAL;
    double cost = (*simulated)(g);
    return std::isfinite(cost) ? cost : HUGE_VAL;
  }
};

ControllerGains gains_of(const std::vector<double>& x) {
  return {std::exp(x[0]), std::exp(x[1]), std::exp(x[2])};
}

std::string describe(const ControllerGains& g) {
  char line[128];
  std::snprintf(line, sizeof line, "gamma = %.4g, l1 = %.4g, l2 = %.4g", g.gamma, g.l1, g.l2);
  return line;
}

double search_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* s = static_cast<Search*>(data);
  ControllerGains g = gains_of(x);
  double value = s->evaluate(g);
  ++s->evaluations;
  bool better = !s->have_best || (s->maximise() ? value > s->best : value < s->best);
  if (better) {
    s->best = value;
    s->best_gains = g;
    s->have_best = true;
  }
  const TuningOptions& o = *s->options;
  if (o.progress && o.progress_every > 0 && s->evaluations % o.progress_every == 0) {
    char line[256];
    std::snprintf(line, sizeof line, "tune: evaluation %d: %s -> %.6g (best %.6g)", s->evaluations,
                  describe(g).c_str(), value, s->best);
    o.progress(line);
  }
  return value;
}

// The reference data for the simulated model's D* and the planning bounds.
CertificateReference scenario_reference(const Scenario& s, const Equilibrium& plant,
                                        const CertificateModel& model) {
  return certificate_reference(check_validity(*s.reference, plant.dilution(), model.dilution_min,
                                              model.dilution_max, s.validity));
}

void check_range(const GainRange& r, const std::string& field) {
  if (!(r.min > 0) || !(r.max >= r.min) || !std::isfinite(r.max)) {
    throw InputError(field, "[" + format_number(r.min) + ", " + format_number(r.max) + "]",
                     "must be a range 0 < min <= max");
  }
}

}  // namespace

TuningOptions tuning_options(const std::string& objective) {
  TuningOptions o;
  if (objective == "simulated") {
    o.objective = TuningOptions::Objective::kSimulated;
    o.max_evaluations = 60, o.progress_every = 5;
  } else if (objective == "guaranteed") {
    o.max_evaluations = 200, o.progress_every = 20;
  } else {
    throw InputError("tuning.objective", objective, "must be 'guaranteed' or 'simulated'");
  }
  return o;
}

void validate_tuning(const TuningOptions& options) {
  validate(options.certificate);
  check_range(options.gamma, "tuning.gamma_range");
  check_range(options.l1, "tuning.l1_range");
  check_range(options.l2, "tuning.l2_range");
  if (options.max_evaluations < 1) {
    throw InputError("tuning.max_evaluations", std::to_string(options.max_evaluations),
                     "must be at least 1");
  }
}

TuningResult tune_gains(const CertificateModel& model, const CertificateReference& reference,
                        const ControllerGains& initial, const TuningOptions& options,
                        const GainObjective& simulated) {
  validate_tuning(options);
  bool guaranteed = options.objective == TuningOptions::Objective::kGuaranteed;
  if (!guaranteed && !simulated) {
    throw InputError("tuning.objective", "simulated", "needs a simulation objective");
  }
  Search s{&model, &reference, &options, &simulated, options.certificate, 0, 0, {}, false};
  s.certificate.tradeoff_fractions.clear();
  TuningResult r;
  r.objective = guaranteed ? (options.use_supremum ? "guaranteed_rate_supremum" : "guaranteed_rate")
                           : "simulated_ise";
  r.maximise = guaranteed;
  r.initial = initial;
  std::vector<GainRange> box{options.gamma, options.l1, options.l2};
  std::vector<double> x{std::log(initial.gamma), std::log(initial.l1), std::log(initial.l2)};
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < 3; ++i) {
    lo.push_back(std::log(box[i].min));
    hi.push_back(std::log(box[i].max));
    if (!std::isfinite(x[i])) x[i] = 0.5 * (lo[i] + hi[i]);  // non-positive initial gain
    x[i] = std::clamp(x[i], lo[i], hi[i]);
  }
  r.initial_objective = s.evaluate(initial);
  r.initial_certificate = compute_certificate(model, reference, initial, options.certificate);

  nlopt::opt opt(nlopt::LN_SBPLX, 3);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  if (guaranteed) {
    opt.set_max_objective(search_objective, &s);
  } else {
    opt.set_min_objective(search_objective, &s);
  }
  opt.set_xtol_rel(options.relative_tolerance);
  opt.set_maxeval(options.max_evaluations);
  std::vector<double> step;
  for (std::size_t i = 0; i < 3; ++i) step.push_back(std::max(0.05, 0.25 * (hi[i] - lo[i])));
  opt.set_initial_step(step);
  double value = 0;
  nlopt::result code = nlopt::FAILURE;
  try {
    code = opt.optimize(x, value);
    r.stop_reason = code == nlopt::MAXEVAL_REACHED ? "evaluation budget reached" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    r.stop_reason = "stopped by round-off";
  } catch (const nlopt::forced_stop&) {
    r.stop_reason = "forced stop";
  }
  r.evaluations = s.evaluations + 1;
  // keep the initial gains when the search found nothing better
  bool improved =
      s.have_best && (guaranteed ? s.best > r.initial_objective : s.best < r.initial_objective);
  r.best = improved ? s.best_gains : initial;
  r.best_objective = improved ? s.best : r.initial_objective;
  r.best_certificate = compute_certificate(model, reference, r.best, options.certificate);
  r.tuned_controller.gains = r.best;
  return r;
}

GainObjective exact_plant_objective(const Equilibrium& plant_equilibrium, const AgeFunction& x0,
                                    ReferencePtr reference, const ControllerOptions& base,
                                    const DilutionBounds& bounds, const ClosedLoopOptions& loop) {
  validate_closed_loop(loop);
  // The plant does not depend on the controller (plant.h): build it once.
  auto plant = std::make_shared<CharacteristicsPlant>(plant_equilibrium, x0, loop.horizon);
  return [plant, reference, base, bounds, loop](const ControllerGains& gains) {
    ControllerOptions controller = base;
    controller.gains = gains;
    ClosedLoopResult run = simulate_closed_loop(*plant, *reference, controller, bounds, loop);
    return compute_metrics(run, bounds).integral_squared_log_error;
  };
}

TuningResult tune_scenario(const Scenario& scenario, const TuningOptions& options) {
  if (!scenario.reference) throw InputError("reference", "", "is required");
  validate_tuning(options);
  Equilibrium plant = Equilibrium::compute(scenario.simulated_model());
  CertificateModel model = scenario_certificate_model(scenario, plant);
  GainObjective ise;
  if (options.objective == TuningOptions::Objective::kSimulated) {
    ise = exact_plant_objective(plant, resolve_initial_profile(scenario.initial_profile, plant),
                                scenario.reference, scenario.controller,
                                {scenario.model.dilution_min, scenario.model.dilution_max},
                                scenario.simulation);
  }
  TuningResult r = tune_gains(model, scenario_reference(scenario, plant, model),
                              scenario.controller.gains, options, ise);
  r.tuned_controller = scenario.controller;
  r.tuned_controller.gains = r.best;
  r.warnings = tuning_box_warnings(scenario);
  return r;
}

std::vector<std::string> tuning_box_warnings(const Scenario& scenario) {
  if (!scenario.uncertainty) return {};
  return {"the uncertainty box (" + box_text(*scenario.uncertainty) +
          ") is not used by tuning: the gains are tuned for the nominal plant; certify the "
          "tuned scenario over the box (yieldtrack certify) to see what they give there"};
}

PolePlacementResult tune_by_pole_placement(const Scenario& scenario, double rate,
                                           const std::string& field) {
  if (!scenario.reference) throw InputError("reference", "", "is required");
  Equilibrium plant = Equilibrium::compute(scenario.simulated_model());
  const Spectrum spectrum = rightmost_roots(plant);  // for |Re s1|
  PolePlacementResult r;
  r.requested_rate = rate;
  r.gains = place_gains(rate, spectral_gap(spectrum), field);
  r.asymptotic_rate = asymptotic_rate(spectrum, r.gains, scenario.controller.sample_period);
  CertificateModel model = scenario_certificate_model(scenario, plant);
  r.certificate = compute_certificate(model, scenario_reference(scenario, plant, model), r.gains);
  r.certificate.asymptotic_rate = r.asymptotic_rate;
  r.warnings = tuning_box_warnings(scenario);
  return r;
}

}  // namespace yieldtrack
