// yieldtrack fit FIT.json --output RESULT.json [--model-out MODEL.json] [--plots DIR]
// Fits the constants named in FIT.json to the reactor logs it names (the
// exact plant's free output, Ceres least squares), prints the estimates with
// their intervals and what the data can tell, writes the result JSON (and the
// fitted model, the figures) atomically.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include <yieldtrack/identify/fit.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/report/fit_figures.h>

namespace yieldtrack::cli {
namespace {

struct FitArguments {
  std::string spec, output, model_out, plots;
};

void check_outputs(const FitArguments& o) {
  std::vector<io::OutputFile> outputs{{"--output", o.output}, {"--model-out", o.model_out}};
  if (!o.plots.empty()) {
    io::prepare_output_folder("--plots", o.plots);
    for (const auto& f : io::outputs_in("--plots", o.plots, report::fit_figure_names()))
      outputs.push_back(f);
  }
  check_outputs_of(o.spec, outputs);
}

std::string interval_text(const std::optional<double>& low, const std::optional<double>& high) {
  return "[" + (low ? significant(*low, 4) : std::string("none")) + ", " +
         (high ? significant(*high, 4) : std::string("none")) + "]";
}

void print_estimate(const ParameterEstimate& e) {
  std::cout << "  " << e.name << " = " << significant(e.value, 5);
  if (std::isfinite(e.standard_error)) {
    std::cout << " +- " << significant(e.standard_error, 3) << "  (95 %: ["
              << significant(e.interval_low, 4) << ", " << significant(e.interval_high, 4) << "]";
  } else {
    std::cout << "  (standard error undetermined";
  }
  if (e.profiled) std::cout << "; profile " << interval_text(e.profile_low, e.profile_high);
  std::cout << ")\n";
}

void print_summary(const FitResult& r, const FitArguments& o) {
  const ModelUnits& units = r.fitted_model.units;
  std::cout << "yieldtrack fit " << o.spec << ": " << r.samples << " samples from "
            << r.experiments.size() << (r.experiments.size() == 1 ? " log" : " logs") << ", noise "
            << noise_name(r.noise) << "\n"
            << units_note(units);
  for (const ParameterEstimate& e : r.estimates) print_estimate(e);
  std::string dilution = significant(r.equilibrium_dilution, 5);
  if (std::isfinite(r.equilibrium_dilution_se))
    dilution += " +- " + significant(r.equilibrium_dilution_se, 2);
  std::cout << "  residual sd " << significant(r.residual_sd, 3)
            << "; D* = " << value_with_unit(dilution, rate_unit(units));
  std::cout << "; " << (r.converged ? "converged" : "NOT converged") << " in " << r.iterations
            << " iterations (best of " << r.starts.size() << " starts)\n";
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
  for (const std::string& n : r.notes) std::cout << "  note: " << n << "\n";
}

int run(const FitArguments& o) {
  check_outputs(o);
  const io::FitDocument doc = io::load_fit_file(o.spec);
  const FitResult result = fit(doc.spec);
  const io::Json json = io::fit_result_json(result, doc);
  if (!o.model_out.empty()) io::write_json_atomically(o.model_out, json["fitted_model"]);
  io::write_json_atomically(o.output, json);
  print_summary(result, o);
  std::cout << "  wrote " << o.output << (o.model_out.empty() ? "" : " and " + o.model_out) << "\n";
  if (!o.plots.empty())
    for (const auto& file : report::write_fit_figures(result, o.plots))
      std::cout << "  wrote " << file.string() << "\n";
  return 0;
}

}  // namespace

void add_fit_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<FitArguments>();
  auto* command = app.add_subcommand(
      "fit",
      "Estimate a model's constants from reactor logs (t, D, y): bounded least squares on the\n"
      "exact plant's free output, standard errors, 95 % and profile-likelihood intervals,\n"
      "correlations, and what the data cannot tell apart.\n\n"
      "Example:\n  yieldtrack fit examples/fit/fit.json --output fit_result.json "
      "--model-out fitted_model.json --plots fit_figures\n");
  command->add_option("spec", options->spec, "FIT.json (docs/fit.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--output,-o", options->output, "result JSON file (written atomically)")
      ->required();
  command->add_option("--model-out", options->model_out,
                      "also write the fitted model (the model JSON with the estimates), ready "
                      "for plan-reference, verify-tracking and sweep");
  command->add_option(
      "--plots", options->plots,
      "write fit.svg (data, fit, 95 % band), residuals.svg and profiles.svg into DIR");
  command->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace yieldtrack::cli
