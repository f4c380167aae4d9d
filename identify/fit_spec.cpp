// Checks of a fit's spec before anything is computed (identify/fit_spec.h).
#include <algorithm>
#include <cmath>
#include <set>

#include "identify/formula_names.h"
#include <yieldtrack/identify/fit_spec.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

std::string noise_name(NoiseModel noise) {
  return noise == NoiseModel::kRelative ? "relative" : "absolute";
}

namespace {

using identify_detail::function_names;

std::set<std::string> model_names(const ModelSpec& model) {
  std::set<std::string> names;
  for (const FunctionSpec* f : {&model.mortality, &model.birth_kernel, &model.output_weight})
    names.merge(function_names(*f));
  return names;
}

std::set<std::string> profile_names(const FitSpec& spec) {
  std::set<std::string> names;
  for (const Experiment& e : spec.experiments) {
    const ProfileSpec& x0 = e.initial_profile;
    if (x0.function) names.merge(function_names(*x0.function));
    if (!x0.equilibrium_name.empty()) names.insert(x0.equilibrium_name);
  }
  return names;
}

void check_bounds(const EstimatedConstant& e) {
  if (!std::isfinite(e.lower) || !std::isfinite(e.upper) || !(e.lower < e.upper))
    throw InputError(e.field + ".bounds",
                     "[" + format_number(e.lower) + ", " + format_number(e.upper) + "]",
                     "must be two finite numbers [lower, upper] with lower < upper");
  if (!std::isfinite(e.initial) || e.initial < e.lower || e.initial > e.upper)
    throw InputError(e.field + ".initial", format_number(e.initial),
                     "must lie inside its bounds [" + format_number(e.lower) + ", " +
                         format_number(e.upper) + "]");
}

void check_estimate(const FitSpec& spec, const EstimatedConstant& e,
                    const std::set<std::string>& in_model,
                    const std::set<std::string>& in_profiles) {
  if (e.name.empty()) throw InputError(e.field, "\"\"", "an estimated name must not be empty");
  const ModelSpec& model = spec.model;
  if (model.calibrate && model.calibrate->constant == e.name)
    throw InputError(e.field, e.name,
                     "the model calibrates " + e.name +
                         " (so that D* = " + format_number(model.calibrate->equilibrium_dilution) +
                         "): it is not free; remove \"calibrate\" from the model to estimate it");
  if (spec.profile_constants.count(e.name))
    throw InputError(e.field, e.name,
                     "is also given a fixed value in \"constants\"; give one or the other");
  const bool model_constant = model.constants.count(e.name) > 0;
  if (!in_profiles.count(e.name) && !(model_constant && in_model.count(e.name)))
    throw InputError(e.field, e.name,
                     model_constant
                         ? "is a constant of the model that no formula of the model and no initial "
                           "profile uses: the data cannot depend on it"
                         : "is used nowhere: it is neither a constant of the model nor a name used "
                           "by an initial profile");
  check_bounds(e);
}

void check_profile_constants(const FitSpec& spec, const std::set<std::string>& in_profiles) {
  for (const auto& [name, value] : spec.profile_constants) {
    const std::string field = "constants." + name;
    if (spec.model.constants.count(name))
      throw InputError(field, name,
                       "is a constant of the model: change it in the model, or estimate it");
    if (!in_profiles.count(name)) throw InputError(field, name, "is used by no initial profile");
    if (!std::isfinite(value)) throw InputError(field, format_number(value), "must be finite");
  }
}

void check_equilibrium_names(const FitSpec& spec) {
  for (const Experiment& e : spec.experiments) {
    const std::string& name = e.initial_profile.equilibrium_name;
    if (name.empty()) continue;
    const bool estimated = std::any_of(spec.estimate.begin(), spec.estimate.end(),
                                       [&](const EstimatedConstant& c) { return c.name == name; });
    if (!estimated && !spec.profile_constants.count(name))
      throw InputError(e.initial_profile.field + ".equilibrium", name,
                       "names neither an estimated name nor one of \"constants\"");
  }
}

void check_options(const FitOptions& o) {
  if (o.starts < 1) throw InputError("starts", std::to_string(o.starts), "must be >= 1");
  if (o.max_iterations < 1)
    throw InputError("max_iterations", std::to_string(o.max_iterations), "must be >= 1");
  if (o.samples < 0)
    throw InputError("samples", std::to_string(o.samples), "must be >= 0 (0: all)");
  static const char* losses[] = {"none", "huber", "cauchy", "soft_l1"};
  if (std::none_of(std::begin(losses), std::end(losses),
                   [&](const char* l) { return o.loss.type == l; }))
    throw InputError("loss.type", "\"" + o.loss.type + "\"",
                     "must be \"none\", \"huber\", \"cauchy\" or \"soft_l1\"");
  if (!(o.loss.scale > 0) || !std::isfinite(o.loss.scale))
    throw InputError("loss.scale", format_number(o.loss.scale), "must be a positive number");
}

}  // namespace

void validate_fit_spec(const FitSpec& spec) {
  if (spec.experiments.empty()) throw InputError("data", "[]", "needs at least one reactor log");
  for (const Experiment& e : spec.experiments)
    check_reactor_log(e.log, spec.model.dilution_min, spec.model.dilution_max);
  validate_estimates(spec);
  check_options(spec.options);
}

void validate_estimates(const FitSpec& spec) {
  if (spec.estimate.empty())
    throw InputError("estimate", "{}", "name at least one constant to estimate");
  const std::set<std::string> in_model = model_names(spec.model), in_profiles = profile_names(spec);
  std::set<std::string> seen;
  for (const EstimatedConstant& e : spec.estimate) {
    if (!seen.insert(e.name).second) throw InputError(e.field, e.name, "is estimated twice");
    check_estimate(spec, e, in_model, in_profiles);
  }
  check_profile_constants(spec, in_profiles);
  check_equilibrium_names(spec);
}

}  // namespace yieldtrack
