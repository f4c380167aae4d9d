#include <algorithm>
#include <cmath>
#include <cstdio>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/certificate_coverage.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/scenario_assumptions.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

CertificateModel scenario_certificate_model(const Scenario& scenario, const Equilibrium& plant) {
  ScenarioAssumptionOptions options;
  options.reference = false;  // B2 is the reference's part (certificate_reference)
  const StandingAssumptions checks = scenario_assumptions(scenario, plant, options);
  require_standing_assumptions(checks, scenario_fields(scenario));
  return certificate_model(plant, checks);
}

namespace {

// max |e| over the times of `run` in [from, to].
double max_log_error(const ClosedLoopResult& run, double from, double to) {
  double m = 0;
  for (std::size_t i = 0; i < run.t.size(); ++i)
    if (run.t[i] >= from && run.t[i] <= to) m = std::max(m, std::abs(run.log_error[i]));
  return m;
}

}  // namespace

ScenarioCertificate certify_scenario(const Scenario& scenario,
                                     const ScenarioCertificateOptions& options,
                                     const ValidityReport* known_validity) {
  if (!scenario.reference) throw InputError("reference", "", "is required");
  validate_controller(scenario.controller);
  ScenarioCertificate out;
  const std::shared_ptr<const Equilibrium> plant_equilibrium =
      options.known_plant_equilibrium
          ? options.known_plant_equilibrium
          : std::make_shared<const Equilibrium>(Equilibrium::compute(scenario.simulated_model()));
  const Equilibrium& plant = *plant_equilibrium;
  const AgeFunction x0 = resolve_initial_profile(scenario.initial_profile, plant);
  ScenarioAssumptionOptions checked;
  checked.initial_profile = &x0;
  checked.known_validity = known_validity;
  checked.known = options.known_assumptions.get();
  const StandingAssumptions checks = scenario_assumptions(scenario, plant, checked);
  // A reference outside Y makes the certificate NOT VALID (its reasons), not an input error.
  require_standing_assumptions(checks, scenario_fields(scenario), true);
  out.validity = *checks.b2;
  CertificateModel model = certificate_model(plant, checks);
  model.b3_margins = options.known_b3_margins.get();
  out.certificate = compute_certificate(model, certificate_reference(out.validity),
                                        scenario.controller.gains, options.certificate);
  out.certificate.asymptotic_rate =
      options.known_asymptotic_rate
          ? *options.known_asymptotic_rate
          : asymptotic_rate(rightmost_roots(plant), scenario.controller.gains,
                            scenario.controller.sample_period);
  if (scenario.plant_model) {
    out.warnings.push_back("certified for the simulated plant model (D* = " +
                           format_number(plant.dilution()) + "), not the planning model");
  }
  if (scenario.controller.sample_period > 0) {
    out.warnings.push_back(
        "sampled data: Theorem 1 covers the continuous-time controller only; the certificate "
        "is computed for it and does not cover the sample period " +
        significant(scenario.controller.sample_period, 4) + " of this scenario");
  }
  if (!options.check_simulation) return out;
  if (!out.certificate.valid) {
    out.warnings.push_back("simulation check skipped: the certificate is not valid");
    return out;
  }
  validate_closed_loop(scenario.simulation);
  CharacteristicsPlant exact(plant, x0, scenario.simulation.horizon,
                             scenario.plant.characteristics);
  ControllerOptions controller = scenario.controller;
  controller.sample_period = 0;  // the theorem's continuous-time law
  ClosedLoopResult run = simulate_closed_loop(
      exact, *scenario.reference, controller,
      {scenario.model.dilution_min, scenario.model.dilution_max}, scenario.simulation);
  out.lyapunov = check_lyapunov(exact, run, out.certificate, options.lyapunov);
  return out;
}

}  // namespace yieldtrack

namespace yieldtrack {

std::string certificate_contradiction(const Certificate& certificate, const Scenario& scenario,
                                      const ClosedLoopResult& run) {
  if (!certificate.valid || run.t.empty()) return {};
  const double end = run.t.back();
  const double last = max_log_error(run, 0.75 * end, end);
  const double before = max_log_error(run, 0.5 * end, 0.75 * end);
  if (!(last > 1e-3) || last < 0.9 * before) return {};
  const std::string what =
      "THE RUN DOES NOT CONVERGE although the certificate is VALID: max "
      "|ln(y/y_ref)| = " +
      significant(last, 4) + " on [" + significant(0.75 * end, 4) + ", " + significant(end, 4) +
      "], not 10 % below " + significant(before, 4) + " on [" + significant(0.5 * end, 4) + ", " +
      significant(0.75 * end, 4) + "]";
  if (scenario.controller.sample_period > 0)
    return what + "; the sample period " + significant(scenario.controller.sample_period, 4) +
           " is outside what Theorem 1 covers (continuous time): shorten it";
  const CertificateCoverage coverage = certificate_coverage(scenario);
  if (!coverage.covers_run)
    return what + "; this run is outside what Theorem 1 covers (" +
           certificate_coverage_text(coverage) + ")";
  return what +
         "; this contradicts Theorem 1: check the plant's accuracy (--compare) and the "
         "scenario";
}

}  // namespace yieldtrack
