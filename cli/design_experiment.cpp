// yieldtrack design-experiment EXPERIMENT.json --output PLAN.csv [--json REPORT.json]
// Chooses D-optimal sampling times for a fit of the named constants, writes
// them as a reactor log in fit's CSV format (empty y) and prints the
// predicted standard errors against equally spaced sampling.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include <yieldtrack/identify/experiment_design.h>
#include <yieldtrack/io/design_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack::cli {
namespace {

struct DesignArguments {
  std::string spec, output, json;
};

// A predicted number, or "undetermined" where equal spacing cannot tell.
std::string number_text(double value) {
  return std::isfinite(value) ? significant(value, 3) : std::string("undetermined");
}

std::string times_text(const std::vector<double>& times) {
  std::string text;
  for (double t : times) text += (text.empty() ? "" : ", ") + significant(t, 4);
  return text;
}

void print_summary(const DesignResult& r, const DesignSpec& d, const DesignArguments& o) {
  const std::string& time = d.model.units.time;
  std::cout << "yieldtrack design-experiment " << o.spec << ": " << d.samples << " samples on [0, "
            << value_with_unit(significant(d.duration, 4), time) << "], noise "
            << noise_name(d.noise) << " " << significant(d.noise_level, 3) << "\n"
            << units_note(d.model.units);
  std::cout << "  D-optimal sampling times: " << times_text(r.times) << "\n";
  std::cout << "  predicted standard errors:  D-optimal  equally spaced\n";
  for (std::size_t j = 0; j < r.parameters.size(); ++j)
    std::cout << "    " << std::left << std::setw(22)
              << (r.parameters[j] + " = " + significant(r.nominal[j], 4)) << std::setw(11)
              << number_text(r.standard_errors[j]) << number_text(r.equal_standard_errors[j])
              << "\n";
  if (!std::isfinite(r.equal_log_det)) {
    std::cout << "  equally spaced samples do not determine every name (F is singular)\n";
    return;
  }
  std::cout << "  confidence volume D-optimal / equally spaced: "
            << significant(std::exp(0.5 * (r.equal_log_det - r.log_det)), 3) << " (log det F "
            << significant(r.log_det, 5) << " vs " << significant(r.equal_log_det, 5) << ")\n";
}

int run(const DesignArguments& o) {
  check_outputs_of(o.spec, {{"--output", o.output}, {"--json", o.json}});
  const DesignSpec spec = io::load_design_file(o.spec);
  const DesignResult result = design_experiment(spec);
  io::write_file_atomically(o.output, io::design_plan_csv(result));
  if (!o.json.empty()) io::write_json_atomically(o.json, io::design_result_json(result));
  print_summary(result, spec, o);
  std::cout << "  wrote " << o.output << (o.json.empty() ? "" : " and " + o.json) << "\n";
  return 0;
}

}  // namespace

void add_design_experiment_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<DesignArguments>();
  auto* command = app.add_subcommand(
      "design-experiment",
      "Choose the sampling times of an experiment (D-optimal: the smallest predicted\n"
      "confidence volume of a fit), write them in fit's CSV format and compare the\n"
      "predicted standard errors with equally spaced sampling.\n\n"
      "Example:\n  yieldtrack design-experiment examples/fit/design.json --output plan.csv\n");
  command->add_option("spec", options->spec, "EXPERIMENT.json (docs/fit.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--output,-o", options->output,
                   "the plan: CSV t,D,y,measure (written atomically)")
      ->required();
  command->add_option("--json", options->json,
                      "also write the design (times, predicted standard errors) as JSON");
  command->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace yieldtrack::cli
