// yieldtrack pipeline PIPELINE.json --out-dir DIR: plan, verify on the
// Galerkin and exact plants, certify, and write the outputs and summary.
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include "cli/option_names.h"
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/workflow/pipeline.h>

namespace yieldtrack::cli {
namespace {

struct PipelineArguments {
  std::string pipeline_file;
  std::string out_dir;
  bool quiet = false;
  bool csv = false;
  bool allow_large_run = false;
  BoxSampleOptions box;  // the plants of an uncertainty box
};

// The fixed files the pipeline writes into its output folder.
std::vector<std::string> pipeline_outputs() {
  std::vector<std::string> names{"reference.json", "result.json",  "certificate.json",
                                 "summary.md",     "summary.json", "tracking.svg",
                                 "reference.svg",  "residual.svg", "reference.csv"};
  for (const std::string& plant : io::plant_names()) {
    names.push_back("result_" + plant + ".json");
    names.push_back("tracking_" + plant + ".csv");
  }
  return names;
}

int run(const PipelineArguments& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(args.out_dir, ec)) {
    check_outputs_of(args.pipeline_file,
                     io::outputs_in("--out-dir", args.out_dir, pipeline_outputs()));
  }
  validate_as_options([&] { validate(args.box); });
  const io::PipelineSpec spec = io::load_pipeline_file(args.pipeline_file);
  io::ResourceEstimate estimate = io::estimate_pipeline(spec);
  io::add(estimate, io::estimate_pipeline_outputs(spec, args.csv));
  io::enforce_limits(estimate, {}, args.allow_large_run);
  io::prepare_output_folder("--out-dir", args.out_dir);
  workflow::PipelineOptions options;
  options.out_dir = args.out_dir;
  options.csv = args.csv;
  options.box = args.box;
  if (!args.quiet) {
    options.progress = [](const std::string& line) { std::cerr << "pipeline: " << line << "\n"; };
  }
  const workflow::PipelineResult result = workflow::run_pipeline(spec, options);
  std::cout << units_note(spec.plan.model.units, "") << result.plan.summary.one_line() << "\n";
  std::cout << certificate_summary(result.certificate) << "\n";
  if (result.box) std::cout << result.box->line << "\n";
  for (std::size_t i = 0; i < result.summary.plants.size(); ++i) {
    const report::PlantOutcome& p = result.summary.plants[i];
    std::cout << p.plant << ": final |ln(y/y_ref)| = " << p.final_abs_error;
    if (result.box) {
      const RobustVerification& runs = result.box->runs[i];
      std::cout << "; at most " << runs.worst_final_error << " over the box's " << runs.plants
                << " plants (" << runs.in_class << " with the reference in class Y)";
    }
    std::cout << "\n";
  }
  const fs::path dir = fs::path(args.out_dir);
  std::cout << "summary: " << (dir / "summary.md").string() << "\n";
  std::cout << "figures:";
  for (const report::FigureLink& f : result.summary.figures)
    std::cout << " " << (dir / f.file).string();
  std::cout << "\n";
  return 0;
}

}  // namespace

void add_pipeline_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<PipelineArguments>();
  auto* command = app.add_subcommand(
      "pipeline",
      "Plan a yield reference (Ipopt), verify it in closed loop on the Galerkin model and the\n"
      "exact plant, certify the rate L(y_ref) of Theorem 1, and write reference.json,\n"
      "result.json, certificate.json, summary.md, summary.json and SVG figures. With an\n"
      "uncertainty box (the plan's, or the pipeline's own \"uncertainty\" in its place), the\n"
      "plan holds for every plant of the box, and the box's vertices and a seeded sample of\n"
      "plants are certified and run too (\"robust\" in certificate.json and result.json).\n\n"
      "Example:\n  yieldtrack pipeline examples/pipeline/paper_startup.json --out-dir "
      "out/startup\n");
  command->add_option("PIPELINE", args->pipeline_file, "pipeline JSON file")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out-dir", args->out_dir, "output folder (created if missing)")->required();
  command->add_flag("--quiet", args->quiet, "no progress messages on stderr");
  command->add_flag("--csv", args->csv, "also write every series as CSV (tracking_<plant>.csv)");
  command->add_option("--samples", args->box.samples,
                      "with an uncertainty box: interior plants certified and run beside its "
                      "vertices (default 16)");
  command->add_option("--seed", args->box.seed, "seed of those plants (default 1)");
  add_allow_large_run(command, args->allow_large_run);
  command->callback([&action, args] { action = [args] { return run(*args); }; });
}

}  // namespace yieldtrack::cli
