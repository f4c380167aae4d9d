#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include <yieldtrack/io/certificate_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/plan_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/result_json.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/planner/robust_plan.h>
#include <yieldtrack/report/csv.h>
#include <yieldtrack/report/plot.h>
#include <yieldtrack/report/summary.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/report/verification_figures.h>
#include <yieldtrack/tracker/certificate_scenario.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/galerkin_plant.h>
#include <yieldtrack/tracker/scenario_assumptions.h>
#include <yieldtrack/workflow/pipeline.h>

namespace yieldtrack::workflow {
namespace {

using namespace report;  // figures, CSV and the summary

namespace fs = std::filesystem;
using io::Json;

class Progress {
 public:
  explicit Progress(const PipelineOptions& options) : options_(options) {}
  void step(const std::string& what) {
    if (!options_.progress) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::ostringstream line;
    line.precision(2);
    line << std::fixed << "[" << seconds << " s] " << what;
    options_.progress(line.str());
  }

 private:
  const PipelineOptions& options_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

double planned_from(const PipelineSpec& spec, const PipelineResult& result) {
  return spec.plan.from_initial ? result.plan.reference->value(0.0) : spec.plan.request.from;
}

// What the plan promises to produce: its price (harvest), demand (demand) and
// capacity bounds (transitions default to [min(from, to), max(from, to)]).
ProductionOptions plan_production(const PipelineSpec& spec, const PipelineResult& result) {
  const PlanRequest& q = spec.plan.request;
  ProductionOptions p;
  if (q.objective == PlanObjectiveType::kHarvest) p.weight = q.weight;
  if (q.objective == PlanObjectiveType::kDemand) p.demand = q.demand;
  p.y_min = q.y_min;
  p.y_max = q.y_max;
  if (q.kind == PlanKind::kTransition) {
    const double from = planned_from(spec, result);
    if (!p.y_min) p.y_min = std::min(from, q.to);
    if (!p.y_max) p.y_max = std::max(from, q.to);
  }
  return p;
}

ReferencePlot reference_plot(const PipelineSpec& spec, const PipelineResult& result) {
  ReferencePlot plot;
  const YieldReference& reference = *result.plan.reference;
  const double horizon = std::max(spec.simulation.horizon, reference.tail().time);
  const int n = 800;
  for (int k = 0; k <= n; ++k) {
    const double t = horizon * k / n;
    plot.t.push_back(t);
    plot.y_ref.push_back(reference.value(t));
    plot.log_derivative.push_back(reference.log_derivative(t));
  }
  plot.equilibrium_dilution = result.plan.dilution;
  plot.limits = {spec.plan.model.dilution_min, spec.plan.model.dilution_max};
  plot.margin = result.plan.summary.required_margin;
  const ProductionOptions bounds = plan_production(spec, result);
  plot.y_min = bounds.y_min;
  plot.y_max = bounds.y_max;
  plot.units = spec.plan.model.units;
  return plot;
}

// "from": "initial": the transition starts at y(0) = <p, x0> (the projection
// onto the A3-compatible set keeps <p, x0>).
io::PlanSpec plan_spec_from_initial(const PipelineSpec& spec, const Equilibrium& equilibrium,
                                    PipelineResult& result) {
  io::PlanSpec plan = spec.plan;
  if (!plan.from_initial) return plan;
  plan.request.from =
      check_a3(equilibrium, resolve_initial_profile(spec.initial_profile, equilibrium)).output;
  plan.from_initial = false;
  if (!(plan.request.from > 0)) {
    throw InputError("plan.from", "initial",
                     "<p, x0> = " + format_number(plan.request.from) + " is not positive");
  }
  result.summary.notes.push_back("the transition starts from y(0) = <p, x0> = " +
                                 format_number(plan.request.from) + " (\"from\": \"initial\")");
  return plan;
}

PlanOutcome plan_outcome(const PipelineSpec& spec, const PipelineResult& result) {
  const PlanSummary& s = result.plan.summary;
  PlanOutcome p;
  p.kind = spec.plan.request.kind == PlanKind::kTransition ? "transition" : "periodic";
  p.objective = s.objective_name;
  p.horizon = result.plan.reference->tail().time;
  p.from = planned_from(spec, result);
  p.to = spec.plan.request.to;
  p.objective_value = s.objective;
  p.objective_steady_state = s.objective_steady_state;
  p.margin = s.margin;
  p.sup_ratio = result.validity.sup_ratio;
  p.inf_ratio = result.validity.inf_ratio;
  p.lower_limit = result.validity.limit_lower;
  p.upper_limit = result.validity.limit_upper;
  p.in_class = result.validity.in_class;
  p.solver_status = s.status;
  p.iterations = s.iterations;
  p.seconds = s.seconds;
  p.message = s.message;
  p.robust = robust_plan_line(result.plan);
  return p;
}

double time_mean(const std::vector<double>& t, const std::vector<double>& v) {
  double integral = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    integral += 0.5 * (v[k] + v[k - 1]) * (t[k] - t[k - 1]);
  return integral / (t.back() - t.front());
}

ProductionFigures production_figures(const ProductionReport& r) {
  return {r.harvest, r.revenue, r.demand_misfit, r.capacity_violations};
}

ProductionOutcome production_outcome(const Scenario& scenario, const PipelineResult& result,
                                     std::size_t i) {
  ProductionOutcome out;
  out.plant = result.verifications[i].run.plant;
  out.planned = production_figures(planned_production(*result.plan.reference, result.plan.dilution,
                                                      scenario.simulation.production,
                                                      scenario.simulation.horizon));
  out.achieved = production_figures(result.verifications[i].production);
  return out;
}

PlantOutcome plant_outcome(const ClosedLoopResult& run, const TrackingMetrics& metrics) {
  PlantOutcome p;
  p.plant = run.plant;
  p.horizon = run.t.back();
  p.final_abs_error = std::abs(run.log_error.back());
  for (double e : run.log_error) p.max_abs_error = std::max(p.max_abs_error, std::abs(e));
  p.settling_time = metrics.settling_time;
  p.observed_decay = metrics.decay_rate;
  p.saturation_fraction = metrics.saturation_fraction;
  return p;
}

// The run the pipeline reports first and certifies: the exact plant's, else the first.
std::size_t main_plant(const std::vector<VerificationResult>& verifications) {
  for (std::size_t i = 0; i < verifications.size(); ++i)
    if (verifications[i].run.plant == "characteristics") return i;
  return 0;
}

void write_figures(const PipelineSpec& spec, PipelineResult& result, const fs::path& out_dir) {
  std::vector<TrackingRun> runs;
  for (const VerificationResult& v : result.verifications) runs.push_back(tracking_run(v.run));
  TrackingFigureOptions options;
  if (result.certificate.valid) options.bound = decay_bound(result.certificate);
  options.limits = {spec.plan.model.dilution_min, spec.plan.model.dilution_max};
  options.equilibrium_dilution = result.plan.dilution;
  options.production = plan_production(spec, result);
  options.units = spec.plan.model.units;
  if (!result.verifications.empty()) options.sharp_rate = sharp_rate_line(result.verifications[0]);
  if (result.box)  // the band of the certified plant's runs over the box
    options.y_band = output_band(result.box->runs[main_plant(result.verifications)]);
  write_svg(tracking_figure(runs, options), out_dir / "tracking.svg");
  result.summary.figures.push_back({"Closed-loop tracking on each plant", "tracking.svg"});
  write_svg(reference_figure(reference_plot(spec, result)), out_dir / "reference.svg");
  result.summary.figures.push_back({"Planned reference and its dilution", "reference.svg"});
  if (result.galerkin_residual) {
    const auto found =
        std::find_if(result.verifications.begin(), result.verifications.end(),
                     [](const VerificationResult& v) { return v.run.plant == "galerkin"; });
    ResidualRun residual;
    residual.t = found->run.t;
    residual.residual = *result.galerkin_residual;
    residual.units = spec.plan.model.units;
    write_svg(residual_figure(residual), out_dir / "residual.svg");
    result.summary.figures.push_back({"Galerkin residual r(t)", "residual.svg"});
  }
  for (const FigureLink& f : result.summary.figures) result.files.push_back(f.file);
}

// A1, A2, B1 and A3 of the pipeline (the plan's model with its bounds, the
// simulated model, x0 on it), before anything is planned or written.
void require_pipeline_assumptions(const PipelineSpec& spec, const Equilibrium& planning) {
  const Scenario scenario = pipeline_scenario(spec, nullptr, "characteristics");
  const Equilibrium plant = spec.plant_model ? Equilibrium::compute(*spec.plant_model) : planning;
  ScenarioAssumptionOptions options;
  options.reference = false;  // B2: the planned reference is checked once planned
  options.b3 = false;         // B3: the certificate's part
  const StandingAssumptions checks = scenario_assumptions(scenario, plant, options);
  AssumptionFields fields = scenario_fields(scenario);
  fields.bounds = "plan.model.dilution_bounds";
  if (!spec.plant_model) fields.model = "plan.model";
  require_standing_assumptions(checks, fields);
}

// result.json: the exact plant's run (verify-tracking's format, with the
// certificate) or the first plant's; result_<plant>.json for the others.
// With a box, each gains "robust": its plant's runs over the box (verify-tracking's block).
void write_results(const std::vector<Scenario>& scenarios, PipelineResult& result,
                   const Json& certificate, const fs::path& out_dir) {
  const std::size_t main = main_plant(result.verifications);
  for (std::size_t i = 0; i < result.verifications.size(); ++i) {
    Json json = io::verification_to_json(result.verifications[i], scenarios[i]);
    io::add_certificate(json, certificate);
    if (result.box) json["robust"] = io::robust_verification_json(result.box->runs[i]);
    const std::string& plant = result.verifications[i].run.plant;
    const std::string file = i == main ? "result.json" : "result_" + plant + ".json";
    io::write_json_atomically(out_dir / file, json);
    result.files.push_back(file);
  }
}

void write_csv_files(const PipelineSpec& spec, PipelineResult& result, const fs::path& out_dir) {
  for (const VerificationResult& v : result.verifications) {
    const ClosedLoopResult& run = v.run;
    const std::string file = "tracking_" + run.plant + ".csv";
    io::write_file_atomically(out_dir / file, csv_table({{"t", &run.t},
                                                         {"y", &run.y},
                                                         {"y_ref", &run.y_ref},
                                                         {"dilution", &run.dilution},
                                                         {"feedforward", &run.feedforward},
                                                         {"z1", &run.z1},
                                                         {"z2", &run.z2},
                                                         {"log_error", &run.log_error}}));
    result.files.push_back(file);
  }
  const ReferencePlot plot = reference_plot(spec, result);
  std::vector<double> d_ref(plot.t.size());
  for (std::size_t k = 0; k < plot.t.size(); ++k) {
    d_ref[k] = plot.equilibrium_dilution - plot.log_derivative[k];
  }
  io::write_file_atomically(out_dir / "reference.csv",
                            csv_table({{"t", &plot.t},
                                       {"y_ref", &plot.y_ref},
                                       {"log_derivative", &plot.log_derivative},
                                       {"dilution_ref", &d_ref}}));
  result.files.push_back("reference.csv");
}

// The certified plant's scenario certified, and every plant's scenario run,
// on the same sample of the box's plants.
PipelineBox run_on_box(const std::vector<Scenario>& scenarios, std::size_t main,
                       const ScenarioCertificateOptions& certify, const PipelineResult& result,
                       const Uncertainty& box, const BoxSampleOptions& sample) {
  PipelineBox out;
  out.uncertainty = box;
  out.certificate = certify_over_box(scenarios[main], box, certify, sample);
  for (const Scenario& scenario : scenarios)
    out.runs.push_back(verify_over_box(scenario, box, sample));
  out.line = robust_plan_line(result.plan) + "; " + out.certificate.message;
  return out;
}

// summary.md's notes: what the certificate and the runs over the box found (each says
// that it is a sample).
void add_box_notes(PipelineResult& result) {
  const PipelineBox& box = *result.box;
  result.summary.notes.push_back("certificate over the box " + box_text(box.uncertainty) + ": " +
                                 box.certificate.message);
  for (std::size_t i = 0; i < box.runs.size(); ++i)
    result.summary.notes.push_back("closed loop over the box, " +
                                   result.verifications[i].run.plant +
                                   " plant: " + box.runs[i].message);
}

}  // namespace

Scenario pipeline_scenario(const PipelineSpec& spec, ReferencePtr reference,
                           const std::string& plant) {
  Scenario scenario;
  scenario.model = spec.plan.model;
  scenario.plant_model = spec.plant_model;
  scenario.initial_profile = spec.initial_profile;
  scenario.reference = std::move(reference);
  scenario.controller = spec.controller;
  scenario.simulation = spec.simulation;
  scenario.plant = spec.plant_options;
  scenario.plant.plant = plant;
  scenario.metrics = spec.metrics;
  return scenario;
}

PipelineResult run_pipeline(const PipelineSpec& spec, const PipelineOptions& options) {
  if (!fs::is_directory(options.out_dir)) {
    throw InputError("--out-dir", options.out_dir.string(), "must be an existing folder");
  }
  validate_closed_loop(spec.simulation);
  validate_controller(spec.controller);
  validate(options.box);
  Progress progress(options);
  PipelineResult result;

  progress.step("equilibrium of the model and the standing assumptions");
  const Equilibrium equilibrium = Equilibrium::compute(spec.plan.model);
  require_pipeline_assumptions(spec, equilibrium);
  const double d_star = equilibrium.dilution();
  progress.step("planning (" + objective_name(spec.plan.request.objective) + ") with Ipopt");
  result.plan = io::plan_from_spec(plan_spec_from_initial(spec, equilibrium, result),
                                   spec.plan_options, "plan");
  result.plan.summary.require_usable();  // a failed plan is never passed on
  progress.step("planned: " + result.plan.summary.one_line());
  result.validity = check_validity(*result.plan.reference, d_star, spec.plan.model.dilution_min,
                                   spec.plan.model.dilution_max);

  std::vector<Scenario> scenarios;
  for (const std::string& plant : spec.plants) {
    progress.step("closed loop on the " + plant + " plant");
    scenarios.push_back(pipeline_scenario(spec, result.plan.reference, plant));
    scenarios.back().simulation.production = plan_production(spec, result);
    result.verifications.push_back(verify_tracking(scenarios.back()));
    const VerificationResult& v = result.verifications.back();
    for (const std::string& w : v.warnings) result.plant_warnings.push_back(w);
    if (v.galerkin) result.galerkin_residual = v.galerkin->residual;
  }
  progress.step("certificate (Theorem 1)");
  const std::size_t main = main_plant(result.verifications);
  ScenarioCertificateOptions certify;
  certify.certificate = spec.certificate;
  certify.known_asymptotic_rate = result.verifications[main].asymptotic_rate;
  result.certificate =
      certify_scenario(scenarios[main], certify, &result.verifications[main].validity).certificate;
  if (spec.plan.uncertainty) {
    progress.step("certificate and closed loop on the plants of the box");
    result.box = run_on_box(scenarios, main, certify, result, *spec.plan.uncertainty, options.box);
  }

  // Everything is computed: the outputs are written now (nothing on failure).
  io::write_reference_file(options.out_dir / "reference.json", result.plan);
  result.files.push_back("reference.json");
  const Json certificate_json = io::certificate_to_json(result.certificate);
  Json certificate_file = certificate_json;  // with a box, certify's "robust" block too
  if (result.box) certificate_file["robust"] = io::robust_certificate_json(result.box->certificate);
  io::write_json_atomically(options.out_dir / "certificate.json", certificate_file);
  result.files.push_back("certificate.json");
  write_results(scenarios, result, certificate_json, options.out_dir);

  result.summary.source = spec.source;
  result.summary.units = spec.plan.model.units;
  result.summary.plan = plan_outcome(spec, result);
  result.summary.certificate = result.certificate;
  for (std::size_t i = 0; i < result.verifications.size(); ++i) {
    const VerificationResult& v = result.verifications[i];
    PlantOutcome p = plant_outcome(v.run, v.metrics);
    for (const std::string& w : v.warnings)  // the summary names the plant once
      p.warnings.push_back(w.starts_with(v.run.plant + ": ") ? w.substr(v.run.plant.size() + 2)
                                                             : w);
    if (v.run.plant == "galerkin" && result.galerkin_residual)
      p.mean_residual = time_mean(v.run.t, *result.galerkin_residual);
    result.summary.plants.push_back(p);
    result.summary.production.push_back(production_outcome(scenarios[i], result, i));
  }
  if (result.box) add_box_notes(result);
  if (spec.initial_profile.make_compatible && spec.initial_profile.function) {
    result.summary.notes.push_back("x0 = " + spec.initial_profile.function->description() +
                                   " was projected onto the A3-compatible set (same <p, x0>)");
  }
  progress.step("figures and summary");
  write_figures(spec, result, options.out_dir);
  if (options.csv) write_csv_files(spec, result, options.out_dir);
  result.summary.files = result.files;
  write_summary(result.summary, options.out_dir);
  result.files.push_back("summary.md");
  result.files.push_back("summary.json");
  return result;
}

}  // namespace yieldtrack::workflow
