#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/spectrum.h>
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

ScenarioCertificate certify_scenario(const Scenario& scenario,
                                     const ScenarioCertificateOptions& options) {
  if (!scenario.reference) throw InputError("reference", "", "is required");
  validate_controller(scenario.controller);
  ScenarioCertificate out;
  Equilibrium plant = Equilibrium::compute(scenario.simulated_model());
  CertificateModel model = scenario_certificate_model(scenario, plant);
  out.validity = check_validity(*scenario.reference, plant.dilution(), model.dilution_min,
                                model.dilution_max, scenario.validity);
  out.certificate = compute_certificate(model, certificate_reference(out.validity),
                                        scenario.controller.gains, options.certificate);
  out.certificate.asymptotic_rate = asymptotic_rate(
      compute_spectrum(plant), scenario.controller.gains, scenario.controller.sample_period);
  if (scenario.plant_model) {
    out.warnings.push_back("certified for the simulated plant model (D* = " +
                           format_number(plant.dilution()) + "), not the planning model");
  }
  if (scenario.controller.sample_period > 0) {
    out.warnings.push_back(
        "Theorem 1 is for the continuous-time controller; the scenario's "
        "sample period is ignored by the certificate");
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
