// yieldtrack plan-reference PLAN.json --output REF.json [--samples N]
//     [--max-iterations N] [--tolerance TOL] [--ipopt-print-level L]
// Plans an optimal yield reference (README.md), prints the summary and
// writes the reference JSON atomically. A request that cannot be met (exit 2)
// or a plan Ipopt cannot solve (exit 1) is reported and nothing is written.
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include "cli/option_names.h"
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/planner/robust_plan.h>

namespace yieldtrack::cli {

namespace {

struct PlanReferenceArguments {
  std::string plan;
  std::string output;
  int samples = 201;
  PlanOptions solver;
  bool allow_large_run = false;
};

// The library's rules of Ipopt's options, named as the options typed.
void validate_solver_options(const PlanOptions& solver) {
  validate_as_options([&] {
    try {
      validate(solver);
    } catch (const InputError& e) {
      if (e.field() != "print_level") throw;
      throw InputError("ipopt_print_level", e.value(), e.rule());
    }
  });
}

int run(const PlanReferenceArguments& options) {
  validate_solver_options(options.solver);
  check_outputs_of(options.plan, {{"--output", options.output}});
  const io::PlanSpec spec = io::load_plan_file(options.plan);
  const io::ResourceEstimate estimate = io::estimate_plan(spec, options.samples);
  io::enforce_limits(estimate, {}, options.allow_large_run);
  const RunProgress progress("plan-reference", estimate);
  progress.step("planning with Ipopt");
  const PlannedReference planned = io::plan_from_spec(spec, options.solver);
  std::cout << "yieldtrack plan-reference " << options.plan << "\n"
            << units_note(spec.model.units) << planned.summary.full_report();
  if (const std::string robust = robust_plan_line(planned); !robust.empty())
    std::cout << "  " << robust << "\n";
  planned.summary.require_usable();  // throws: nothing is written
  io::write_reference_file(options.output, planned, options.samples);
  std::cout << "  wrote " << options.output << "\n";
  return 0;
}

}  // namespace

void add_plan_reference_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<PlanReferenceArguments>();
  auto* command = app.add_subcommand(
      "plan-reference",
      "Plan an optimal yield reference y_ref (ln y_ref a B-spline) with Ipopt: a transition\n"
      "(min_time, margin, yield, harvest, demand) or periodic operation (yield, harvest,\n"
      "demand), certified inside the validity class (ValidYref) for every t >= 0.\n\n"
      "Example:\n  yieldtrack plan-reference examples/planner/startup_min_time.json "
      "--output startup.json\n"
      "Exit codes: 0 planned and written, 2 bad or infeasible request (the message names\n"
      "the nearest feasible one, e.g. \"needs duration >= X\"), 1 Ipopt failure.");
  command->add_option("plan", options->plan, "plan JSON file (see README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--output,-o", options->output,
                   "reference JSON to write (atomically), e.g. --output ref.json")
      ->required();
  command
      ->add_option("--samples", options->samples,
                   "number of samples of t, y, ydot, dilution in the output (default 201)")
      ->check(CLI::Range(2, 1000000));
  command->add_option("--max-iterations", options->solver.max_iterations,
                      "Ipopt max_iter, 1..100000 (default 500)");
  command->add_option("--tolerance", options->solver.tolerance,
                      "Ipopt tol, in [1e-14, 1) (default 1e-9)");
  command->add_option("--ipopt-print-level", options->solver.print_level,
                      "Ipopt print_level 0..12 (default 0: silent)");
  add_allow_large_run(command, options->allow_large_run);
  command->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace yieldtrack::cli
