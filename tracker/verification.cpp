#include <cmath>
#include <memory>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/galerkin_bias.h>
#include <yieldtrack/tracker/scenario_assumptions.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {
namespace {

DilutionBounds controller_bounds(const AgeModel& model) {
  return {model.dilution_min, model.dilution_max};
}

// The standing assumptions (B2 for the planning model's D*): an InputError for
// one the input breaks, a warning for one not proven.
void check_assumptions(VerificationResult& result, const Scenario& s, const PrecomputedPlant& p,
                       const ValidityReport* known) {
  ScenarioAssumptionOptions options;
  options.initial_profile = &p.initial_profile;
  options.reference_dilution = p.planning->dilution();
  options.known_validity = known;
  options.b3 = false;  // the certificate's part
  options.known = p.assumptions.get();
  const StandingAssumptions checks = scenario_assumptions(s, *p.simulated, options);
  require_standing_assumptions(checks, scenario_fields(s), s.allow_invalid_reference);
  result.a3 = *checks.a3;
  result.validity = *checks.b2;
  if (!checks.a1.proven) result.warnings.push_back(checks.a1.message);
  if (!result.a3.proven) result.warnings.push_back(result.a3.message);
  if (result.validity.in_class) return;
  if (!result.validity.proven) {  // no violation on the window; the certificate says NOT VALID
    result.warnings.push_back("validity not proven: " + result.validity.reason);
    return;
  }
  result.warnings.push_back("reference not in the class Y (run anyway, allow_invalid_reference): " +
                            result.validity.message);
}

GalerkinDiagnostics galerkin_diagnostics(const GalerkinPlant& plant, const ClosedLoopResult& run) {
  GalerkinDiagnostics d;
  d.eigenvalues = plant.eigenvalues();
  d.basis = plant.options().basis;
  d.pairs = plant.options().pairs;
  GalerkinPlant::ResidualSeries free = plant.free_residuals(run.t);
  for (std::size_t i = 0; i < run.t.size(); ++i)
    free.absolute[i] *= std::exp(-(run.theta[i] - run.plant_dilution * run.t[i]));
  d.residual = std::move(free.absolute);
  d.residual_relative = std::move(free.relative);
  return d;
}

struct PlantRun {
  ClosedLoopResult run;
  std::vector<std::string> warnings;
  std::optional<GalerkinDiagnostics> galerkin;
  double initial_projection = 0;
};

std::shared_ptr<const FactoredPlant> make_factored_plant(const std::string& name, const Scenario& s,
                                                         const Equilibrium& plant_eq,
                                                         const AgeFunction& x0,
                                                         const Spectrum& spectrum) {
  if (name == "characteristics")
    return std::make_shared<CharacteristicsPlant>(plant_eq, x0, s.simulation.horizon,
                                                  s.plant.characteristics);
  if (name == "galerkin")  // its modes need every root of the box, not only the rightmost
    return std::make_shared<GalerkinPlant>(
        plant_eq, spectrum.rightmost_only ? compute_spectrum(plant_eq) : spectrum, x0,
        s.simulation.horizon, s.plant.galerkin);
  return nullptr;
}

PlantRun run_plant(const std::string& name, const Scenario& s, const Equilibrium& plant_eq,
                   const AgeFunction& x0, const Spectrum& spectrum,
                   std::shared_ptr<const FactoredPlant> plant = nullptr) {
  PlantRun out;
  DilutionBounds bounds = controller_bounds(s.model);
  out.initial_projection = plant_eq.projection([&](double a) { return x0(a); });
  if (name == "upwind") {
    UpwindPlant upwind(s.simulated_model(), x0, s.plant.upwind);
    out.run = simulate_closed_loop(upwind, *s.reference, s.controller, bounds, s.simulation);
    out.run.plant_dilution = plant_eq.dilution();
    return out;
  }
  if (!plant) plant = make_factored_plant(name, s, plant_eq, x0, spectrum);
  if (!plant)
    throw InputError("simulation.plant", name,
                     "unknown plant; use \"characteristics\", \"galerkin\" or \"upwind\"");
  out.run = simulate_closed_loop(*plant, *s.reference, s.controller, bounds, s.simulation);
  if (const auto* galerkin = dynamic_cast<const GalerkinPlant*>(plant.get())) {
    out.warnings = galerkin->warnings();
    if (auto bias = galerkin_bias_warning(*galerkin, out.initial_projection))
      out.warnings.push_back(*bias);
    out.galerkin = galerkin_diagnostics(*galerkin, out.run);
  }
  return out;
}

PlantComparison compare_runs(const ClosedLoopResult& a, const ClosedLoopResult& b) {
  PlantComparison c;
  c.plants = {a.plant, b.plant};
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i) {
    double rel = std::abs(b.y[i] / a.y[i] - 1.0);
    c.max_abs_difference_y = std::max(c.max_abs_difference_y, std::abs(b.y[i] - a.y[i]));
    if (rel > c.max_relative_difference_y) {
      c.max_relative_difference_y = rel;
      c.at_time = a.t[i];
    }
  }
  return c;
}

Scenario with_resolved_open_loop(const Scenario& s, double planning_dilution) {
  Scenario out = s;
  out.controller = resolve_open_loop(s.controller, s.reference, planning_dilution);
  return out;
}

}  // namespace

AgeFunction resolve_initial_profile(const InitialProfileSpec& spec, const Equilibrium& plant) {
  if (!spec.function) {
    if (!(spec.equilibrium_output > 0) || !std::isfinite(spec.equilibrium_output)) {
      throw InputError("initial_profile.equilibrium", format_number(spec.equilibrium_output),
                       "must be a positive output y0 (the profile is y0 x*)");
    }
    auto eq = std::make_shared<Equilibrium>(plant);
    double y0 = spec.equilibrium_output;
    return AgeFunction::callable(
        [eq, y0](double a) { return y0 * eq->profile(a); }, format_number(y0) + " x*(a)", {},
        [eq, y0](double from, double to) -> std::optional<Interval> {
          const std::optional<Interval> x = eq->profile_enclosure(from, to);
          if (!x) return std::nullopt;
          return Interval::point(y0) * *x;
        });
  }
  return spec.make_compatible ? make_compatible(plant, *spec.function) : *spec.function;
}

// The equilibria and x0 of a scenario, without its plant.
PrecomputedPlant precompute_equilibria(const Scenario& s) {
  PrecomputedPlant p;
  p.planning = std::make_shared<const Equilibrium>(Equilibrium::compute(s.model));
  p.simulated = s.plant_model
                    ? std::make_shared<const Equilibrium>(Equilibrium::compute(*s.plant_model))
                    : p.planning;
  p.initial_profile = resolve_initial_profile(s.initial_profile, *p.simulated);
  ScenarioAssumptionOptions checks;
  checks.initial_profile = &p.initial_profile;
  checks.reference = false;
  checks.b3 = false;
  p.assumptions =
      std::make_shared<const StandingAssumptions>(scenario_assumptions(s, *p.simulated, checks));
  require_standing_assumptions(*p.assumptions, scenario_fields(s));  // before any plant is built
  // A Galerkin plant needs every root of the box; the others only |Re s1|.
  p.spectrum = std::make_shared<const Spectrum>(
      s.plant.plant == "galerkin" ? compute_spectrum(*p.simulated) : rightmost_roots(*p.simulated));
  return p;
}

PrecomputedPlant precompute_plant(const Scenario& s) {
  PrecomputedPlant p = precompute_equilibria(s);
  p.plant = make_factored_plant(s.plant.plant, s, *p.simulated, p.initial_profile, *p.spectrum);
  return p;
}

ValidityReport scenario_validity(const Scenario& s, double planning_dilution) {
  return check_validity(*s.reference, planning_dilution, s.model.dilution_min, s.model.dilution_max,
                        s.validity);
}

VerificationResult verify_tracking(const Scenario& s, const VerificationOptions& options) {
  if (!s.reference) throw InputError("reference", "", "is required");
  if (s.uncertainty)
    throw InputError(s.uncertainty->path, box_text(*s.uncertainty),
                     "verify_tracking runs the one plant of the scenario; verify_over_box runs the "
                     "plants of a box (as yieldtrack verify-tracking does)");
  validate_controller(s.controller);
  validate_closed_loop(s.simulation);
  VerificationResult result;
  PrecomputedPlant own;
  const PrecomputedPlant& shared =
      options.precomputed ? *options.precomputed : (own = precompute_equilibria(s));
  const Equilibrium& planning = *shared.planning;
  const Equilibrium& plant_eq = *shared.simulated;
  const AgeFunction& x0 = shared.initial_profile;
  const std::shared_ptr<const Spectrum> spectrum =  // null in a PrecomputedPlant built by hand
      shared.spectrum ? shared.spectrum
                      : std::make_shared<const Spectrum>(rightmost_roots(plant_eq));
  result.planning_dilution = planning.dilution();
  result.plant_dilution = plant_eq.dilution();
  check_assumptions(result, s, shared, options.validity.get());
  if (s.plant_model) {
    result.warnings.push_back("the simulated plant model differs from the planning model: D* = " +
                              format_number(result.plant_dilution) + " (plant) vs " +
                              format_number(result.planning_dilution) + " (planning)");
  }
  const Scenario resolved = with_resolved_open_loop(s, planning.dilution());
  PlantRun main = run_plant(s.plant.plant, resolved, plant_eq, x0, *spectrum, shared.plant);
  result.run = std::move(main.run);
  result.initial_projection = main.initial_projection;
  result.galerkin = std::move(main.galerkin);
  for (auto& w : main.warnings) result.warnings.push_back("galerkin: " + w);
  result.metrics = compute_metrics(result.run, controller_bounds(s.model), s.metrics);
  result.production = production_report(result.run, s.simulation.production);
  result.asymptotic_rate =
      asymptotic_rate(*spectrum, s.controller.gains, s.controller.sample_period);
  if (options.compare) {
    auto other = [&](const std::string& name) {
      return name == result.run.plant ? result.run
                                      : run_plant(name, resolved, plant_eq, x0, *spectrum).run;
    };
    result.compared_runs = {other("characteristics"), other("galerkin")};
    result.comparison = compare_runs(result.compared_runs[0], result.compared_runs[1]);
    if (result.comparison->max_relative_difference_y > 1e-3) {
      result.warnings.push_back(
          "compare: galerkin differs from the exact plant by " +
          format_number(result.comparison->max_relative_difference_y) +
          " (relative, in y) at t = " + format_number(result.comparison->at_time) +
          "; more pairs or an initial profile closer to the trial span reduce it");
    }
  }
  return result;
}

}  // namespace yieldtrack
