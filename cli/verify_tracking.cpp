// yieldtrack verify-tracking SCENARIO.json --output RESULT.json [--csv FILE] [--compare]
//     [--plant NAME] [--plots DIR]
// Runs the paper's controller against the chosen plant (exact characteristics,
// Galerkin or upwind), checks A3 and the validity class first, prints a
// summary and writes the result JSON (and CSV) atomically.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include "cli/option_names.h"
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/io/table_reference.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/units.h>
#include <yieldtrack/report/verification_figures.h>
#include <yieldtrack/tracker/certificate_coverage.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/robust_verification.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::cli {
namespace {

struct VerifyTrackingArguments {
  std::string scenario, output, csv, plant, plots;
  bool compare = false, allow_large_run = false;
  BoxSampleOptions box;  // the plants of an uncertainty box
};

// The files verify-tracking writes, checked against its inputs first.
void check_outputs(const VerifyTrackingArguments& o) {
  std::vector<io::OutputFile> outputs{{"--output", o.output}, {"--csv", o.csv}};
  if (!o.plots.empty()) {
    io::prepare_output_folder("--plots", o.plots);
    for (const auto& f :
         io::outputs_in("--plots", o.plots, {"tracking.svg", "reference.svg", "residual.svg"}))
      outputs.push_back(f);
  }
  check_outputs_of(o.scenario, outputs);
}

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

void print_summary(const VerificationResult& r, const Scenario& s) {
  const TrackingMetrics& m = r.metrics;
  const std::string time = s.model.units.time, rate = rate_unit(s.model.units);
  const auto in_time = [&time](double t) { return value_with_unit(num(t), time); };
  const auto in_rate = [&rate](double d) { return value_with_unit(num(d), rate); };
  std::cout << "verify-tracking: plant " << r.run.plant << ", reference " << s.reference->type()
            << ", horizon " << in_time(s.simulation.horizon) << "\n";
  std::cout << units_note(s.model.units);
  std::cout << "  D* planning " << in_rate(r.planning_dilution) << ", plant "
            << in_rate(r.plant_dilution) << "; Pi(x0) = " << num(r.initial_projection) << "\n";
  if (const auto* table = dynamic_cast<const TableReference*>(s.reference.get()))
    std::cout << "  reference " << io::table_fit_summary(table->fit()) << "\n";
  std::cout << "  validity: " << r.validity.message << "\n";
  for (auto [t0, value] : m.max_abs_log_error_after) {
    std::cout << "  max |ln(y/y_ref)| for t >= " << in_time(t0) << ": " << num(value) << "\n";
  }
  std::cout << "  final |ln(y/y_ref)| " << num(std::abs(r.run.log_error.back())) << ", z2 "
            << in_rate(r.run.z2.back()) << " (D* of the plant " << in_rate(r.plant_dilution)
            << ")\n";
  std::cout << "  settling time (1 %): "
            << (m.settling_time ? in_time(*m.settling_time) : std::string("not settled"))
            << "; decay rate " << (m.decay_rate ? in_rate(*m.decay_rate) : std::string("n/a"))
            << "; time saturated " << num(100 * m.saturation_fraction) << " %\n";
  std::cout << "  " << asymptotic_rate_summary(r.asymptotic_rate) << "; observed decay "
            << (m.decay_rate ? in_rate(*m.decay_rate) + " on [" + num(m.decay_fit_start) + ", " +
                                   num(m.decay_fit_end) + "]" + (time.empty() ? "" : " " + time)
                             : std::string("n/a (no decay above the noise floor)"))
            << "\n";
  if (r.comparison) {
    std::cout << "  compare " << r.comparison->plants[0] << " vs " << r.comparison->plants[1]
              << ": max relative difference in y " << num(r.comparison->max_relative_difference_y)
              << " at t = " << in_time(r.comparison->at_time) << "\n";
  }
  for (const auto& w : r.warnings) std::cout << "  warning: " << w << "\n";
}

int run(const VerifyTrackingArguments& o) {
  check_outputs(o);
  validate_as_options([&] { validate(o.box); });
  Scenario boxed = io::load_scenario_file(o.scenario);  // the box's plants on --plant too
  if (!o.plant.empty()) boxed.plant.plant = io::require_plant_name(o.plant, "--plant");
  Scenario scenario = boxed;  // the model as given; the box's plants after it
  scenario.uncertainty.reset();
  io::ResourceEstimate estimate = io::estimate_scenario(scenario);
  if (o.compare) {  // the exact and the Galerkin plant both run
    Scenario other = scenario;
    other.plant.plant = scenario.plant.plant == "galerkin" ? "characteristics" : "galerkin";
    io::add(estimate, io::estimate_scenario(other));
  }
  io::add(estimate,
          io::estimate_verification_outputs(scenario, !o.csv.empty(), o.plots.empty() ? 0 : 3));
  io::enforce_limits(estimate, {}, o.allow_large_run);
  const RunProgress progress("verify-tracking", estimate);
  progress.step("closed loop on the " + scenario.plant.plant + " plant");
  // The equilibria, x0 and the plant once, for the run and the certificate.
  const auto precomputed = std::make_shared<const PrecomputedPlant>(precompute_plant(scenario));
  VerificationResult result = verify_tracking(scenario, {o.compare, precomputed});
  progress.step("certificate (Theorem 1) and outputs");
  ScenarioCertificateOptions certify;
  certify.known_asymptotic_rate = result.asymptotic_rate;  // its spectrum is searched once
  certify.known_plant_equilibrium = precomputed->simulated;
  certify.known_assumptions = precomputed->assumptions;
  const Certificate certificate =
      certify_scenario(scenario, certify, &result.validity).certificate;  // Theorem 1
  // The series go from their vectors straight into the file (no Json copy).
  io::Json json = io::verification_output_json(result, scenario, certificate, false);
  std::optional<RobustVerification> robust;
  if (boxed.uncertainty) {
    progress.step("closed loop on the plants of the box");
    robust = verify_over_box(boxed, *boxed.uncertainty, o.box);
    json["robust"] = io::robust_verification_json(*robust);
  }
  const std::string contradiction = certificate_contradiction(certificate, scenario, result.run);
  if (!contradiction.empty()) json["warnings"].push_back(contradiction);
  if (!o.csv.empty()) io::write_file_atomically(o.csv, io::series_to_csv(result));
  io::write_json_atomically(o.output, json, io::series_number_arrays(json, result));
  print_summary(result, scenario);
  std::cout << "  " << certificate_summary(certificate, certificate_coverage(scenario)) << "\n";
  if (certificate.b3_enclosure_cells > 0) std::cout << "  " << b3_margin_text(certificate) << "\n";
  if (robust)
    std::cout << "  box " << box_text(*boxed.uncertainty) << ": " << robust->message << "\n";
  if (!contradiction.empty()) {
    std::cout << "  WARNING: " << contradiction << "\n";
    std::cerr << "yieldtrack verify-tracking: WARNING: " << contradiction << "\n";
  }
  std::cout << "  wrote " << o.output << (o.csv.empty() ? "" : " and " + o.csv) << "\n";
  if (!o.plots.empty()) {
    for (const auto& file : report::write_verification_figures(
             result, scenario, &certificate, o.plots, robust ? &*robust : nullptr)) {
      std::cout << "  wrote " << file.string() << "\n";
    }
  }
  return 0;
}

}  // namespace

void add_verify_tracking_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<VerifyTrackingArguments>();
  auto* command = app.add_subcommand(
      "verify-tracking",
      "Simulate the paper's controller on a scenario and report tracking metrics.\n\n"
      "Example:\n  yieldtrack verify-tracking examples/paper/transition.json "
      "--output transition_result.json --csv transition.csv --compare --plots figures\n");
  command->add_option("scenario", options->scenario, "scenario JSON file")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--output,-o", options->output, "result JSON file (written atomically)")
      ->required();
  command->add_option("--csv", options->csv, "also write the series as CSV");
  command->add_flag("--compare", options->compare,
                    "run the characteristics and galerkin plants and report the difference in y");
  command->add_option("--plots", options->plots,
                      "write tracking.svg, reference.svg (and residual.svg for galerkin) into DIR; "
                      "with an uncertainty box, tracking.svg shows the band of y over its plants");
  command->add_option("--plant", options->plant,
                      "override simulation.plant: characteristics, galerkin or upwind");
  command->add_option("--samples", options->box.samples,
                      "with an uncertainty box: interior plants run beside its vertices "
                      "(default 16)");
  command->add_option("--seed", options->box.seed, "seed of those plants (default 1)");
  add_allow_large_run(command, options->allow_large_run);
  command->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace yieldtrack::cli
