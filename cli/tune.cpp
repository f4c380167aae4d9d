// yieldtrack tune SCENARIO.json [--objective guaranteed|simulated] [--output FILE]
//     [--gamma-range MIN,MAX] [--l1-range MIN,MAX] [--l2-range MIN,MAX]
//     [--max-evaluations N] [--supremum] [--quiet]
// Tunes the gains (gamma, l1, l2) with NLopt: maximise the guaranteed rate of
// Theorem 1, or minimise int ln(y/y_ref)^2 dt on the exact plant; reports the
// gains and figures before and after; progress on stderr.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/tuning.h>

namespace yieldtrack::cli {
namespace {

struct Options {
  std::string scenario, output, objective = "guaranteed";
  std::string gamma_range, l1_range, l2_range;
  int max_evaluations = 0;  // 0: the objective's default
  bool supremum = false, quiet = false;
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

int run(const Options& o) {
  TuningOptions options;
  if (o.objective == "guaranteed") {
    options.objective = TuningOptions::Objective::kGuaranteed;
  } else if (o.objective == "simulated") {
    options.objective = TuningOptions::Objective::kSimulated;
  } else {
    throw InputError("--objective", o.objective, "must be 'guaranteed' or 'simulated'");
  }
  bool simulated = options.objective == TuningOptions::Objective::kSimulated;
  options.use_supremum = o.supremum;
  options.gamma = parse_range(o.gamma_range, "--gamma-range", options.gamma);
  options.l1 = parse_range(o.l1_range, "--l1-range", options.l1);
  options.l2 = parse_range(o.l2_range, "--l2-range", options.l2);
  options.max_evaluations = o.max_evaluations > 0 ? o.max_evaluations : (simulated ? 60 : 200);
  options.progress_every = simulated ? 5 : 20;
  if (!o.quiet) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  validate_tuning(options);
  Scenario scenario = io::load_scenario_file(o.scenario);
  TuningResult r = tune_scenario(scenario, options);

  std::cout << "yieldtrack tune " << o.scenario << ": " << r.objective << " ("
            << (r.maximise ? "maximise" : "minimise") << "), " << r.evaluations << " evaluations, "
            << r.algorithm << ", " << r.stop_reason << "\n";
  print_row("before", r.initial, r.initial_objective, r.initial_certificate);
  print_row("after", r.best, r.best_objective, r.best_certificate);
  std::cout << "  tuned certificate: " << certificate_summary(r.best_certificate) << "\n";
  if (!o.output.empty()) {
    io::write_json_atomically(o.output, io::tuning_output_json(r, o.scenario));
    std::cout << "  wrote " << o.output << "\n";
  }
  return 0;
}

}  // namespace

void add_tune_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "tune",
      "Tune the controller gains (gamma, l1, l2) within bounds with NLopt (LN_SBPLX):\n"
      "maximise the guaranteed rate L of Theorem 1 (objective 'guaranteed'), or minimise\n"
      "int ln(y/y_ref)^2 dt on the exact plant keeping a valid certificate ('simulated').\n\n"
      "Example:\n  yieldtrack tune examples/paper/scenario_transition.json --objective simulated "
      "--output tuned.json\n"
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
  command->callback([&action, o] { action = [o] { return run(*o); }; });
}

}  // namespace yieldtrack::cli
