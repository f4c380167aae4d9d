// yieldtrack analyze-model MODEL.json [--initial-profile FORMULA] [--make-compatible]
//     [--spectrum-box RE_MIN,RE_MAX,IM_MAX] [--output FILE]
// Loads (and calibrates) a model, computes D*, the spectrum and the
// assumption checks, optionally checks an initial profile (A3) and its
// projection Pi(x0); prints a summary and writes a JSON report.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include "cli/guards.h"
#include <yieldtrack/io/analysis_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/model_analysis.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack::cli {

namespace {

struct AnalyzeModelArguments {
  std::string model;
  std::optional<std::string> profile;  // given, maybe empty (refused)
  bool make_compatible = false;
  std::string box;
  std::string output;
};

SpectrumOptions parse_box(const std::string& text) {
  SpectrumOptions options;
  if (text.empty()) return options;
  std::stringstream in(text);
  std::string part;
  std::vector<double> values;
  while (std::getline(in, part, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError("--spectrum-box", text, "must be three numbers RE_MIN,RE_MAX,IM_MAX");
    }
  }
  if (values.size() != 3)
    throw InputError("--spectrum-box", text, "must be three numbers RE_MIN,RE_MAX,IM_MAX");
  options.re_min = values[0], options.re_max = values[1], options.im_max = values[2];
  return options;
}

std::string root_text(std::complex<double> s) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.5f", s.real());
  std::string text = std::string(buffer) == "-0.00000" ? "0.00000" : buffer;
  if (s.imag() == 0) return text;
  std::snprintf(buffer, sizeof buffer, "%.5f", std::abs(s.imag()));
  return text + (s.imag() > 0 ? " + " : " - ") + buffer + "j";
}

ModelAnalysis analyze(const AgeModel& model, const AnalyzeModelArguments& options) {
  ModelAnalysisOptions o;
  o.source = options.model;
  o.spectrum = parse_box(options.box);
  if (options.profile) {
    if (options.profile->find_first_not_of(" \t") == std::string::npos)
      throw InputError("--initial-profile", "\"" + *options.profile + "\"",
                       "is empty; give a formula in a, e.g. --initial-profile \"exp(-a)\"");
    o.initial_profile =
        AgeFunction::formula(*options.profile, model.constants, "--initial-profile");
  }
  o.make_compatible = options.make_compatible;
  try {
    return analyze_model(model, o);
  } catch (const InputError& e) {  // name the option the user typed
    if (e.field() != "spectrum_box") throw;
    throw InputError("--spectrum-box", e.value(), e.rule());
  }
}

void print_report(const ModelAnalysis& r, const AgeModel& model,
                  const AnalyzeModelArguments& options) {
  std::cout << "yieldtrack analyze-model " << options.model << "\n" << units_note(model.units);
  if (model.calibration) {
    const std::string& name = model.calibration->constant;
    std::cout << "  calibrated " << name << " = " << significant(model.constants.at(name))
              << " so that D* = " << significant(model.calibration->equilibrium_dilution) << "\n";
  }
  std::cout << "  effective age_max = " << significant(model.age_max, 10) << ": "
            << model.support.summary() << "\n";
  std::cout << "  D* = " << significant(r.dilution)
            << "   mean age of k~ = " << significant(r.mean_age) << "\n";
  const Spectrum& spectrum = r.spectrum;
  std::cout << "  spectrum: " << spectrum.counted << " roots counted, " << spectrum.roots.size()
            << " found in " << significant(r.box.re_min) << " < Re s < "
            << significant(r.box.re_max) << ", |Im s| < " << significant(r.box.im_max)
            << (spectrum.complete ? "" : "  (INCOMPLETE)") << "\n   ";
  for (std::size_t i = 0; i < spectrum.roots.size() && i < 7; ++i)
    std::cout << " " << root_text(spectrum.roots[i]) << (i + 1 < spectrum.roots.size() ? "," : "");
  std::cout << (spectrum.roots.size() > 7 ? " ...\n" : "\n");
  for (const auto* check : {&r.a1, &r.a2, &r.b1}) std::cout << "  " << check->message << "\n";
  std::cout << "  " << r.b3.message << "\n";
  if (r.a3) {
    std::cout << "  initial profile x0 = " << r.initial_profile->description() << "\n  "
              << r.a3->message << "\n  y(0) = <p, x0> = " << significant(r.a3->output)
              << "\n  Pi(x0) = " << significant(r.projection)
              << "  (under D = D*, y(t) -> Pi(x0) because <p, x*> = 1)\n";
  }
}

int run(const AnalyzeModelArguments& options) {
  check_outputs_of(options.model, {{"--output", options.output}});
  const AgeModel model = io::load_model_file(options.model);
  const ModelAnalysis r = analyze(model, options);
  print_report(r, model, options);
  // A failed A3 is an input error: reported above, nothing is written.
  if (r.a3 && !r.a3->ok) throw InputError("--initial-profile", *options.profile, r.a3->message);
  if (!options.output.empty()) {
    io::write_json_atomically(options.output, io::analysis_to_json(r, model, options.model));
    std::cout << "  wrote " << options.output << "\n";
  }
  return 0;
}

}  // namespace

void add_analyze_model_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<AnalyzeModelArguments>();
  auto* command = app.add_subcommand(
      "analyze-model",
      "Analyse a model: D* (calibrating a constant if asked), the spectrum, the\n"
      "assumption checks A1, A2, B1, B3 and, with a profile, A3 and Pi(x0).\n\n"
      "Example:\n  yieldtrack analyze-model examples/paper/model.json --initial-profile "
      "\"exp(-a)\" "
      "--make-compatible --output analysis.json\n"
      "Exit codes: 0 ok (B3 may fail: see the report), 2 bad input or a failed A1/A2/B1/A3, "
      "1 numerical failure.");
  command->add_option("model", options->model, "model JSON file (see README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--initial-profile", options->profile,
                      "initial age profile x0(a) as a formula in a; the model's constants and pi "
                      "may be used, e.g. --initial-profile \"exp(-a)\"");
  command->add_flag("--make-compatible", options->make_compatible,
                    "replace x0 by make_compatible(x0): a positive profile with x0(0) = <k, x0> "
                    "and the same <p, x0>");
  command->add_option("--spectrum-box", options->box,
                      "box for the spectrum, RE_MIN,RE_MAX,IM_MAX; default from the ages where "
                      "k~ lives, with l = A or the age below which all but 1e-9 of k~ lies "
                      "(when less than A/2): max(-20/l, -500/A), 2/l, 80/l (the paper's A = 2: "
                      "-10,1,40); the report prints the box used. E.g. --spectrum-box=-5,1,20");
  command->add_option("--output", options->output,
                      "JSON report to write (atomically), e.g. --output analysis.json");
  command->callback([&action, options] { action = [options] { return run(*options); }; });
}

}  // namespace yieldtrack::cli
