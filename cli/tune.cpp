// yieldtrack tune SCENARIO.json [--objective guaranteed|simulated] [--output FILE]
//     [--gamma-range MIN,MAX] [--l1-range MIN,MAX] [--l2-range MIN,MAX]
//     [--max-evaluations N] [--supremum] [--quiet]
//     | yieldtrack tune SCENARIO.json --rate R [--output FILE]
// Tunes the gains (gamma, l1, l2) with NLopt: maximise the guaranteed rate of
// Theorem 1, or minimise int ln(y/y_ref)^2 dt on the exact plant; reports the
// gains and figures before and after; progress on stderr. With --rate: the
// closed-form pole placement for the sharp rate R (below |Re s1|), no search.
// The output JSON holds a "controller" block to paste into a scenario.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include "cli/option_names.h"
#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/tuning.h>

namespace yieldtrack::cli {
namespace {

struct TuneArguments {
  std::string scenario, output, objective = "guaranteed";
  std::string gamma_range, l1_range, l2_range;
  std::optional<int> max_evaluations;  // empty: the objective's default
  std::optional<double> rate;
  bool supremum = false, quiet = false, allow_large_run = false;
};

GainRange parse_range(const std::string& text, const std::string& option, GainRange fallback) {
  if (text.empty()) return fallback;
  std::stringstream in(text);
  GainRange r;
  char comma = 0;
  if (!(in >> r.min >> comma >> r.max) || comma != ',' || !in.eof()) {
    throw InputError(option, text, "must be MIN,MAX (two numbers)");
  }
  return r;
}

void print_row(const char* label, const ControllerGains& g, double objective,
               const Certificate& c) {
  std::printf(
      "  %-8s gamma = %-8.4g l1 = %-8.4g l2 = %-8.4g objective = %-11.6g L = %.4f "
      "(supremum %.4f, %s)\n",
      label, g.gamma, g.l1, g.l2, objective, c.rate, c.rate_supremum, c.binding.c_str());
}

io::Json controller_block(const Scenario& scenario, const ControllerGains& gains) {
  ControllerOptions controller = scenario.controller;
  controller.gains = gains;
  return io::controller_to_json(controller);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cout << "  warning: " << w << "\n";
}

int run_pole_placement(const TuneArguments& o) {
  Scenario scenario = io::load_scenario_file(o.scenario);
  PolePlacementResult r = tune_by_pole_placement(scenario, *o.rate);
  std::printf("yieldtrack tune %s: pole placement for the sharp rate r = %.4g\n",
              o.scenario.c_str(), r.requested_rate);
  std::cout << units_note(scenario.model.units);
  std::printf("  gains gamma = %.6g, l1 = %.6g, l2 = %.6g (eig M = -r, -r +- j r)\n", r.gains.gamma,
              r.gains.l1, r.gains.l2);
  std::cout << "  " << asymptotic_rate_summary(r.asymptotic_rate) << "\n";
  std::cout << "  certificate for these gains: " << certificate_summary(r.certificate) << "\n";
  print_warnings(r.warnings);
  if (!o.output.empty()) {
    io::Json json;
    json["tuning"] = {{"objective", "pole_placement"},
                      {"requested_rate", r.requested_rate},
                      {"gains", io::gains_to_json(r.gains)},
                      {"asymptotic_rate", io::asymptotic_rate_to_json(r.asymptotic_rate)},
                      {"certificate", io::certificate_to_json(r.certificate)},
                      {"warnings", r.warnings}};
    json["controller"] = controller_block(scenario, r.gains);
    json["scenario"] = o.scenario;
    io::write_json_atomically(o.output, json);
    std::cout << "  wrote " << o.output << "\n";
  }
  return 0;
}

int run(const TuneArguments& o) {
  if (o.rate) return run_pole_placement(o);
  TuningOptions options;
  validate_as_options([&] { options = tuning_options(o.objective); }, "tuning.");
  const bool simulated = options.objective == TuningOptions::Objective::kSimulated;
  options.use_supremum = o.supremum;
  options.gamma = parse_range(o.gamma_range, "--gamma-range", options.gamma);
  options.l1 = parse_range(o.l1_range, "--l1-range", options.l1);
  options.l2 = parse_range(o.l2_range, "--l2-range", options.l2);
  options.max_evaluations = o.max_evaluations.value_or(options.max_evaluations);
  if (!o.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  // the library's rules, named as the options typed: tuning.l1_range -> --l1-range
  validate_as_options([&] { validate_tuning(options); }, "tuning.");
  check_outputs_of(o.scenario, {{"--output", o.output}});
  Scenario scenario = io::load_scenario_file(o.scenario);
  if (simulated) {  // every evaluation runs the closed loop on the exact plant
    Scenario exact = scenario;
    exact.plant.plant = "characteristics";
    const io::ResourceEstimate estimate =
        io::repeated(io::estimate_scenario(exact), options.max_evaluations,
                     "--max-evaluations = " + std::to_string(options.max_evaluations));
    io::enforce_limits(estimate, {}, o.allow_large_run);
  }
  TuningResult r = tune_scenario(scenario, options);

  std::cout << "yieldtrack tune " << o.scenario << ": " << r.objective << " ("
            << (r.maximise ? "maximise" : "minimise") << "), " << r.evaluations << " evaluations, "
            << r.algorithm << ", " << r.stop_reason << "\n"
            << units_note(scenario.model.units);
  print_row("before", r.initial, r.initial_objective, r.initial_certificate);
  print_row("after", r.best, r.best_objective, r.best_certificate);
  std::cout << "  tuned certificate: " << certificate_summary(r.best_certificate) << "\n";
  print_warnings(r.warnings);
  if (!o.output.empty()) {
    io::write_json_atomically(o.output, io::tuning_output_json(r, o.scenario));
    std::cout << "  wrote " << o.output << "\n";
  }
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<TuneArguments>();
  auto* command = app.add_subcommand(
      "tune",
      "Tune the controller gains (gamma, l1, l2) within bounds with NLopt (LN_SBPLX):\n"
      "maximise the guaranteed rate L of Theorem 1 (objective 'guaranteed'), or minimise\n"
      "int ln(y/y_ref)^2 dt on the exact plant keeping a valid certificate ('simulated'),\n"
      "or place the gains in closed form for a sharp rate (--rate).\n"
      "The output's \"controller\" block can be pasted into the scenario.\n\n"
      "Example:\n  yieldtrack tune examples/paper/certify_transition.json --objective simulated "
      "--max-evaluations 10 --output tuned.json\n"
      "Exit codes: 0 done, 2 bad input, 1 numerical failure.");
  command->add_option("scenario", o->scenario, "scenario JSON file (as for verify-tracking)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--objective", o->objective, "guaranteed (default) or simulated");
  command->add_option("--output", o->output, "JSON file to write (atomically)");
  command->add_option("--gamma-range", o->gamma_range, "MIN,MAX for gamma (default 0.5,10)");
  command->add_option("--l1-range", o->l1_range, "MIN,MAX for l1 (default 0.5,20)");
  command->add_option("--l2-range", o->l2_range, "MIN,MAX for l2 (default 0.5,50)");
  command->add_option("--max-evaluations", o->max_evaluations,
                      "evaluation budget (default 200 guaranteed, 60 simulated)");
  command->add_flag("--supremum", o->supremum,
                    "guaranteed: maximise the supremum min(beta1, sigma_max, mu1) instead of L");
  command->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  command->add_option("--rate", o->rate,
                      "instead of a search: place the gains in closed form so that the error "
                      "decays at this sharp rate (must be below |Re s1|)");
  add_allow_large_run(command, o->allow_large_run);
  command->callback([&action, o] { action = [o] { return run(*o); }; });
}

}  // namespace yieldtrack::cli
