// yieldtrack certify SCENARIO.json [--output FILE] [--target-fraction F]
//     [--overshoot-cap LOG10] [--overshoot-deviation Z] [--sigma S] [--M M]
//     [--alpha1 A] [--alpha2 A] [--check-simulation] [--series]
// The certificate of Theorem 1 for a scenario: the guaranteed rate L(y_ref),
// its supremum, which term binds, the analysis parameters, the rate/overshoot
// trade-off; optionally V checked along a run on the exact plant.
// Exit 0 also when the certificate is not valid (the reasons are reported).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include "cli/option_names.h"
#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/robust_certificate.h>

namespace yieldtrack::cli {
namespace {

struct CertifyArguments {
  std::string scenario, output;
  double target_fraction = 0.9, overshoot_deviation = 0.1, alpha2 = 1.0;
  std::optional<double> overshoot_cap, sigma, M, alpha1;
  bool check_simulation = false, series = false, allow_large_run = false;
  BoxSampleOptions robust;
};

CertificateOptions certificate_options(const CertifyArguments& o) {
  CertificateOptions c;
  c.target_fraction = o.target_fraction;
  c.overshoot_deviation = o.overshoot_deviation;
  c.alpha2 = o.alpha2;
  c.log10_overshoot_cap = o.overshoot_cap;
  c.sigma = o.sigma;
  c.M = o.M;
  c.alpha1 = o.alpha1;
  validate_as_options([&] { validate(c); });  // the library's rules, named as options
  return c;
}

// A fixed analysis parameter outside the range the proof admits is a bad
// option (exit 2), not a certificate with a meaningless rate.
void reject_bad_parameters(const Certificate& c) {
  for (const RejectedParameter& p : c.rejected_parameters)
    throw InputError("--" + p.name, format_number(p.value), p.rule);
}

int run(const CertifyArguments& o) {
  check_outputs_of(o.scenario, {{"--output", o.output}});
  ScenarioCertificateOptions options;
  options.certificate = certificate_options(o);
  options.check_simulation = o.check_simulation;
  Scenario scenario = io::load_scenario_file(o.scenario);
  if (o.check_simulation) {
    Scenario exact = scenario;  // the simulation check runs the exact plant
    exact.plant.plant = "characteristics";
    io::enforce_limits(io::estimate_scenario(exact), {}, o.allow_large_run);
  }
  validate_as_options([&] { validate(o.robust); });
  Scenario nominal = scenario;
  nominal.uncertainty.reset();
  ScenarioCertificate result = certify_scenario(nominal, options);
  reject_bad_parameters(result.certificate);
  std::optional<RobustCertificate> robust;
  if (scenario.uncertainty)
    robust = certify_over_box(scenario, *scenario.uncertainty, options, o.robust);

  std::cout << "yieldtrack certify " << o.scenario << "\n"
            << units_note(scenario.model.units) << certificate_report(result.certificate);
  for (const auto& w : result.warnings) std::cout << "  warning: " << w << "\n";
  if (robust)
    std::cout << "  box " << box_text(*scenario.uncertainty) << ": " << robust->message << "\n";
  if (result.lyapunov) {
    std::cout << "  simulation check (exact plant): " << (result.lyapunov->ok ? "OK" : "VIOLATED")
              << "\n    " << result.lyapunov->message << "\n";
  }
  if (!o.output.empty()) {
    io::write_json_atomically(o.output, io::certify_output_json(result, o.scenario, o.series,
                                                                robust ? &*robust : nullptr));
    std::cout << "  wrote " << o.output << "\n";
  }
  return 0;
}

}  // namespace

void add_certify_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<CertifyArguments>();
  auto* command = app.add_subcommand(
      "certify",
      "The certificate of Theorem 1: the guaranteed exponential rate L(y_ref) of V\n"
      "(V <= e^{-L t/2} V0 e^{max(0,V0-1)}; the state bound decays at L/4), its supremum\n"
      "min(beta1, sigma_max, mu1) over the free analysis parameters, which term binds\n"
      "(observer, internal, reference), and the rate/overshoot trade-off.\n\n"
      "Example:\n  yieldtrack certify examples/paper/certify_transition.json --output cert.json\n"
      "Exit codes: 0 done (also when the certificate is not valid: see 'reasons'), 2 bad "
      "input, 1 numerical failure.");
  command->add_option("scenario", o->scenario, "scenario JSON file (as for verify-tracking)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--output", o->output, "JSON file to write (atomically)");
  command->add_option("--target-fraction", o->target_fraction,
                      "reach this fraction of the supremum rate with the smallest overshoot "
                      "(default 0.9)");
  command->add_option("--overshoot-cap", o->overshoot_cap,
                      "instead: the largest rate with log10 kappa(z0) <= this cap");
  command->add_option("--overshoot-deviation", o->overshoot_deviation,
                      "z0 = ||ln x0/x_ref||_inf + |e0| at which kappa is evaluated (default 0.1)");
  command->add_option("--sigma", o->sigma, "fix sigma (0 < sigma < sigma_max)");
  command->add_option("--M", o->M, "fix M (> e^{2 sigma A} beta2 / sigma)");
  command->add_option("--alpha1", o->alpha1, "fix alpha1 (above the bound of the proof)");
  command->add_option("--alpha2", o->alpha2, "alpha2 > 0 (default 1)");
  command->add_flag("--check-simulation", o->check_simulation,
                    "run the closed loop on the exact plant and check V against its bounds");
  command->add_flag("--series", o->series, "with --check-simulation: write the V series too");
  command->add_option("--samples", o->robust.samples,
                      "with an uncertainty box: interior plants certified beside its vertices "
                      "(default 16)");
  command->add_option("--seed", o->robust.seed, "seed of those plants (default 1)");
  command->add_option("--proof-boxes", o->robust.proof.max_boxes,
                      "with an uncertainty box: sub-boxes the proof of the rate over the whole "
                      "box may use (default 64; 0: sample only, no proof)");
  add_allow_large_run(command, o->allow_large_run);
  command->callback([&action, o] { action = [o] { return run(*o); }; });
}

}  // namespace yieldtrack::cli
