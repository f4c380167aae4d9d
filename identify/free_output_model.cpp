// g(tau; theta) = ln <p, u[tau]> by the exact plant (identify/free_output_model.h).
#include <cmath>

#include "identify/formula_names.h"
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack {

namespace {

bool profile_uses(const ProfileSpec& x0, const std::string& name) {
  if (x0.equilibrium_name == name) return true;
  return x0.function && identify_detail::function_names(*x0.function).count(name) > 0;
}

}  // namespace

FreeOutputModel::FreeOutputModel(FitSpec spec, std::vector<std::vector<double>> times,
                                 std::vector<double> horizon)
    : spec_(std::move(spec)), times_(std::move(times)), horizon_(std::move(horizon)) {
  if (times_.size() != spec_.experiments.size() || horizon_.size() != times_.size())
    throw std::invalid_argument(
        "FreeOutputModel: one list of times and one horizon per experiment");
  for (const EstimatedConstant& e : spec_.estimate) {
    const bool in_model = spec_.model.constants.count(e.name) > 0;
    model_constant_.push_back(in_model);
    std::vector<bool> row;
    for (const Experiment& x : spec_.experiments)
      row.push_back(in_model || profile_uses(x.initial_profile, e.name));
    affects_.push_back(row);
  }
}

bool FreeOutputModel::affects(int j, int experiment) const { return affects_[j][experiment]; }

std::shared_ptr<const Equilibrium> FreeOutputModel::equilibrium(
    const Eigen::VectorXd& theta) const {
  ModelSpec model = spec_.model;
  for (int j = 0; j < parameters(); ++j)
    if (model_constant_[j]) model.constants[spec_.estimate[j].name] = theta[j];
  return std::make_shared<const Equilibrium>(Equilibrium::compute(build_model(model)));
}

Constants FreeOutputModel::profile_constants(const Eigen::VectorXd& theta) const {
  Constants constants = spec_.profile_constants;
  for (int j = 0; j < parameters(); ++j)
    if (!model_constant_[j]) constants[spec_.estimate[j].name] = theta[j];
  return constants;
}

Constants FreeOutputModel::model_constants(const Eigen::VectorXd& theta) const {
  return equilibrium(theta)->model().constants;
}

AgeFunction FreeOutputModel::initial_profile(const Equilibrium& equilibrium,
                                             const Eigen::VectorXd& theta, int experiment) const {
  const ProfileSpec& x0 = spec_.experiments[experiment].initial_profile;
  Constants constants = equilibrium.model().constants;
  for (const auto& [name, value] : profile_constants(theta)) constants[name] = value;
  InitialProfileSpec resolved;
  if (x0.function) {
    check_table_ages(*x0.function, equilibrium.model().age_max);
    resolved.function = make_function(*x0.function, constants);
  } else {
    resolved.equilibrium_output =
        x0.equilibrium_name.empty() ? x0.equilibrium_level : constants.at(x0.equilibrium_name);
    if (!(resolved.equilibrium_output > 0) || !std::isfinite(resolved.equilibrium_output))
      throw InputError(x0.field + ".equilibrium", format_number(resolved.equilibrium_output),
                       "the level y0 of an equilibrium profile must be positive");
  }
  resolved.make_compatible = x0.make_compatible;
  try {
    return resolve_initial_profile(resolved, equilibrium);
  } catch (const InputError& e) {
    throw InputError(x0.field, e.value(), e.rule());
  }
}

Eigen::VectorXd FreeOutputModel::log_output(const Equilibrium& equilibrium,
                                            const Eigen::VectorXd& theta, int experiment) const {
  const AgeFunction x0 = initial_profile(equilibrium, theta, experiment);
  const CharacteristicsPlant plant(equilibrium, x0, horizon_[experiment], spec_.options.plant);
  const std::vector<double>& tau = times_[experiment];
  const double d_star = equilibrium.dilution();
  Eigen::VectorXd g(static_cast<Eigen::Index>(tau.size()));
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const double h = plant.free_output(tau[i]);
    if (!(h > 0) || !std::isfinite(h))
      throw NumericalError("the free output <p, u[t]> of " +
                           spec_.experiments[experiment].log.source + " is " + format_number(h) +
                           " at t - t0 = " + format_number(tau[i]) +
                           " (not positive): the initial profile or the constants give no "
                           "positive yield there");
    g[static_cast<Eigen::Index>(i)] = std::log(h) + d_star * tau[i];
  }
  return g;
}

FreeOutputModel::Prediction FreeOutputModel::evaluate(const Eigen::VectorXd& theta) const {
  const std::shared_ptr<const Equilibrium> eq = equilibrium(theta);
  Prediction p;
  p.dilution = eq->dilution();
  for (int e = 0; e < experiments(); ++e) p.log_output.push_back(log_output(*eq, theta, e));
  return p;
}

}  // namespace yieldtrack
