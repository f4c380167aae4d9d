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
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

CertificateModel scenario_certificate_model(const Scenario& scenario, const Equilibrium& plant) {
  CertificateModel m = certificate_model(plant);
  m.dilution_min = scenario.model.dilution_min;
  m.dilution_max = scenario.model.dilution_max;
  m.b1 = m.equilibrium_dilution > m.dilution_min && m.equilibrium_dilution < m.dilution_max;
  return m;
}

namespace {

// The reference check for the plant's D*, reused when `known` is for the same limits.
ValidityReport plant_validity(const Scenario& scenario, const CertificateModel& model,
                              const ValidityReport* known) {
  const double lower = model.equilibrium_dilution - model.dilution_max;
  const double upper = model.equilibrium_dilution - model.dilution_min;
  if (known && known->limit_lower == lower && known->limit_upper == upper) return *known;
  return check_validity(*scenario.reference, model.equilibrium_dilution, model.dilution_min,
                        model.dilution_max, scenario.validity);
}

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
  CertificateModel model = scenario_certificate_model(scenario, plant);
  out.validity = plant_validity(scenario, model, known_validity);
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
  AgeFunction x0 = resolve_initial_profile(scenario.initial_profile, plant);
  A3Check a3 = check_a3(plant, x0);
  if (!a3.ok) throw InputError("initial_profile", "", a3.message);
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
