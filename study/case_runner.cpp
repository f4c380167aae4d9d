// Running one case of a sweep (scenario, pipeline or fit) into a CaseResult.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "study/case_box.h"
#include <yieldtrack/identify/fit.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/case_runner.h>
#include <yieldtrack/study/json_path.h>
#include <yieldtrack/tracker/scenario_analysis.h>
#include <yieldtrack/workflow/pipeline.h>

namespace yieldtrack::study {

namespace {

using io::number_or_null;

Json optional_number(const std::optional<double>& value) {
  return value ? number_or_null(*value) : Json(nullptr);
}

void add_tracking_metrics(const VerificationResult& r, Json& metrics) {
  double max_error = 0;
  for (double e : r.run.log_error) max_error = std::max(max_error, std::abs(e));
  metrics["converged"] = r.metrics.settling_time.has_value();
  metrics["settling_time_1_percent"] = optional_number(r.metrics.settling_time);
  metrics["max_abs_log_error"] = number_or_null(max_error);
  metrics["final_abs_log_error"] =
      r.run.log_error.empty() ? Json(nullptr) : number_or_null(std::abs(r.run.log_error.back()));
  metrics["integral_squared_log_error"] = number_or_null(r.metrics.integral_squared_log_error);
  metrics["saturation_fraction"] = number_or_null(r.metrics.saturation_fraction);
  metrics["decay_rate"] = optional_number(r.metrics.decay_rate);
  metrics["equilibrium_dilution"] = number_or_null(r.plant_dilution);  // D* of the case's plant
}

// The certificate of a verified case: the run's validity report and sharp
// rate, the plant's D* and standing assumptions (B3 included) are reused.
void add_certificate_metrics(const Scenario& scenario, const VerificationResult& verified,
                             const ScenarioAnalysis& analysis, Json& metrics) {
  const ScenarioCertificate c = certify_verified(scenario, verified, analysis);
  metrics["certificate.valid"] = c.certificate.valid;
  metrics["certificate.rate"] = number_or_null(c.certificate.rate);
  metrics["certificate.binding"] = c.certificate.binding;
}

// The certificates on the plants of the case's box, as `yieldtrack certify`
// computes them (certify_over_box): how many of how many plants are VALID
// and the least rate L over them; the plants' analyses shared across cases.
void add_box_metrics(const Scenario& boxed, const SweepSpec& spec, const std::string& plant_key,
                     const std::string& validity_key, PlantCache& plants, Json& metrics) {
  const BoxCertificates r =
      box_certificates(boxed, spec.box_sample, plant_key, validity_key, plants);
  metrics["robust_certified"] = r.certified;
  metrics["robust_plants"] = r.plants;
  metrics["robust_worst_rate"] = number_or_null(r.worst_rate);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "; ") + line;
  return text;
}

// What the plant depends on: the case without the controller, the
// reference and the other settings that only the closed loop reads.
std::string plant_key(Json json, const std::string& plant) {
  for (const char* key :
       {"controller", "reference", "allow_invalid_reference", "certificate", "plants"})
    json.erase(key);
  if (json.contains("plan") && json["plan"].is_object())
    json["plan"] = json["plan"].value("model", Json());
  json["plant"] = plant;
  return json.dump();
}

// What the reference's validity depends on: the case without the controller
// and the settings that only the plants or the certificate read.
std::string validity_key(Json json) {
  for (const char* key : {"controller", "certificate", "plants", "plant_model", "initial_profile"})
    json.erase(key);
  return json.dump();
}

// `reference_key` non-empty: the validity report is shared by the cases with that key.
struct VerifiedCase {
  VerificationResult result;
  std::shared_ptr<const ScenarioAnalysis> analysis;
};

VerifiedCase verify_into(const SweepSpec& spec, const Scenario& scenario, const std::string& key,
                         PlantCache& plants, CaseResult& result,
                         const std::string& reference_key = "") {
  VerificationOptions options;
  const auto analysis = plants.get(key, [&] { return analyse_scenario(scenario, spec.certify); });
  options.precomputed = analysis->plant;
  if (!reference_key.empty()) {
    const double planning_dilution = options.precomputed->planning->dilution();
    options.validity = plants.validity(
        reference_key, [&] { return scenario_validity(scenario, planning_dilution); });
  }
  VerificationResult r = verify_tracking(scenario, options);
  add_tracking_metrics(r, result.metrics);
  result.message = joined(r.warnings);
  return {std::move(r), analysis};
}

// Whether the parameter's path is in one of the base's top-level `blocks`.
bool enters(const Parameter& p, std::initializer_list<const char*> blocks) {
  const std::string block = p.path.substr(0, p.path.find_first_of(".["));
  return std::any_of(blocks.begin(), blocks.end(), [&](const char* b) { return block == b; });
}

// Whether a parameter of the sweep enters one of `blocks`.
bool varies(const SweepSpec& spec, std::initializer_list<const char*> blocks) {
  return std::any_of(spec.vary.begin(), spec.vary.end(),
                     [&](const Parameter& p) { return enters(p, blocks); });
}

// Whether every parameter is in one of `blocks`.
bool only_varies(const SweepSpec& spec, std::initializer_list<const char*> blocks) {
  return std::all_of(spec.vary.begin(), spec.vary.end(),
                     [&](const Parameter& p) { return enters(p, blocks); });
}

// The case's scenario, with the blocks no parameter changes taken from the
// base's (parsed once); the whole case read when the base does not parse.
Scenario case_scenario(const SweepSpec& spec, const Json& json, PlantCache& shared) {
  io::KnownScenarioBlocks known;
  known.models = !varies(spec, {"model", "plant_model"});
  known.initial_profile = !varies(spec, {"initial_profile"});
  known.reference = !varies(spec, {"reference"});
  if (!known.models && !known.reference) return io::parse_scenario(json, spec.base_dir);
  std::shared_ptr<const Scenario> base;
  try {
    base = shared.base([&] { return io::parse_scenario(spec.base, spec.base_dir); });
  } catch (const std::exception&) {  // a varied block may be what breaks the base
    return io::parse_scenario(json, spec.base_dir);
  }
  known.scenario = base.get();
  return io::parse_scenario(json, spec.base_dir, known);
}

void run_scenario(const SweepSpec& spec, const Json& json, PlantCache& plants, CaseResult& result) {
  Scenario scenario = case_scenario(spec, json, plants);
  std::optional<Scenario> boxed;  // with a box: the model as given, then the box's plants
  if (scenario.uncertainty) {
    boxed = scenario;
    scenario.uncertainty.reset();
  }
  const auto plant = [&] { return plant_key(json, scenario.plant.plant); };
  const auto validity = [&] { return validity_key(json); };
  // A key no parameter changes is made once.
  const std::string plant_text =
      only_varies(spec, {"controller", "reference", "allow_invalid_reference", "certificate"})
          ? *plants.key("plant", plant)
          : plant();
  const std::string validity_text =
      only_varies(spec, {"controller", "certificate", "plant_model", "initial_profile"})
          ? *plants.key("validity", validity)
          : validity();
  const VerifiedCase verified =
      verify_into(spec, scenario, plant_text, plants, result, validity_text);
  if (spec.certify)
    add_certificate_metrics(scenario, verified.result, *verified.analysis, result.metrics);
  if (boxed) add_box_metrics(*boxed, spec, plant_text, validity_text, plants, result.metrics);
}

void run_pipeline_case(const SweepSpec& spec, const Json& json, PlantCache& plants,
                       CaseResult& result) {
  const io::PipelineSpec pipeline = io::parse_pipeline(json, spec.base_dir, "sweep case");
  const PlannedReference planned =
      plan_reference(pipeline.plan.request, pipeline.plan.model, pipeline.plan_options);
  result.metrics["plan.ok"] = planned.summary.ok;
  result.metrics["plan.objective"] = number_or_null(planned.summary.objective);
  result.metrics["plan.margin"] = number_or_null(planned.summary.margin);
  planned.summary.require_usable();
  result.metrics["plan.duration"] = number_or_null(planned.reference->tail().time);
  const auto& names = pipeline.plants;
  const std::string plant = std::find(names.begin(), names.end(), "characteristics") != names.end()
                                ? "characteristics"
                                : names.front();
  const Scenario scenario = workflow::pipeline_scenario(pipeline, planned.reference, plant);
  const VerifiedCase verified = verify_into(spec, scenario, plant_key(json, plant), plants, result);
  if (spec.certify)
    add_certificate_metrics(scenario, verified.result, *verified.analysis, result.metrics);
}

// A fit: the estimates with their standard errors, D* and the residual sd.
void run_fit_case(const SweepSpec& spec, const Json& json, CaseResult& result) {
  const FitResult r = fit(io::parse_fit(json, spec.base_dir).spec);
  result.metrics["fit.converged"] = r.converged;
  result.metrics["fit.residual_sd"] = number_or_null(r.residual_sd);
  result.metrics["fit.equilibrium_dilution"] = number_or_null(r.equilibrium_dilution);
  result.metrics["fit.equilibrium_dilution_se"] = number_or_null(r.equilibrium_dilution_se);
  for (const ParameterEstimate& e : r.estimates) {
    result.metrics["estimate." + e.name + ".value"] = number_or_null(e.value);
    result.metrics["estimate." + e.name + ".standard_error"] = number_or_null(e.standard_error);
  }
  result.message = joined(r.warnings);
}

std::vector<std::string> fit_metric_names(const SweepSpec& spec) {
  std::vector<std::string> names{"fit.converged", "fit.residual_sd", "fit.equilibrium_dilution",
                                 "fit.equilibrium_dilution_se"};
  for (const auto& [name, estimate] : spec.base.at("estimate").items()) {
    names.push_back("estimate." + name + ".value");
    names.push_back("estimate." + name + ".standard_error");
  }
  return names;
}

}  // namespace

std::vector<std::string> metric_names(const SweepSpec& spec) {
  if (spec.fit) return fit_metric_names(spec);
  std::vector<std::string> names;
  if (spec.pipeline) names = {"plan.ok", "plan.objective", "plan.margin", "plan.duration"};
  for (const char* name :
       {"converged", "settling_time_1_percent", "max_abs_log_error", "final_abs_log_error",
        "integral_squared_log_error", "saturation_fraction", "decay_rate", "equilibrium_dilution"})
    names.emplace_back(name);
  if (spec.certify)
    for (const char* name : {"certificate.valid", "certificate.rate", "certificate.binding"})
      names.emplace_back(name);
  if (spec.box)
    for (const char* name : {"robust_certified", "robust_plants", "robust_worst_rate"})
      names.emplace_back(name);
  return names;
}

Json case_json(const SweepSpec& spec, const std::vector<Json>& values) {
  Json json = spec.base;
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    const std::string field = "vary[" + std::to_string(j) + "].path";
    set_at(json, parse_json_path(spec.vary[j].path, field), values[j], spec.vary[j].path, field);
  }
  return json;
}

CaseResult run_case(const SweepSpec& spec, long index, const std::vector<Json>& values,
                    PlantCache& plants) {
  CaseResult result;
  result.index = index;
  result.values = values;
  result.status = "ok";
  try {
    const Json json = case_json(spec, values);
    if (spec.fit)
      run_fit_case(spec, json, result);
    else if (spec.pipeline)
      run_pipeline_case(spec, json, plants, result);
    else
      run_scenario(spec, json, plants, result);
  } catch (const InputError& e) {
    result.status = "input_error";
    result.message = e.what();
  } catch (const NumericalError& e) {
    result.status = "numerical_error";
    result.message = e.what();
  } catch (const std::exception& e) {
    result.status = "numerical_error";
    result.message = e.what();
  }
  return result;
}

}  // namespace yieldtrack::study
