// What `fit` estimates, from what (the FIT.json format, typed; io/fit_json.h
// reads it):
//   the model as written (ModelSpec: formulas with constants), one or more
//   experiments (a reactor log and the culture's age profile x0 at its first
//   row), the names to estimate with their start values and bounds, the noise
//   model, and the options of the search.
// An estimated name is a constant of the model or a name used only by the
// initial profiles (a profile's own constant, the level of an equilibrium
// profile). Fixed values of profile-only names are `profile_constants`.
//
// Residuals (identify/fit.h): with theta_i = int_{t_0}^{t_i} D,
//   relative noise (default):  r_i = ln y_i + theta_i - ln <p, u[tau_i]>
//   absolute noise:            r_i = y_i - exp(-theta_i) <p, u[tau_i]>
// where u is the D = 0 solution from x0 (D factors out, tracker/plant.h).
//
// Thread safety: plain values; safe to share read-only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/identify/reactor_log.h>
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/tracker/characteristics_plant.h>

namespace yieldtrack {

enum class NoiseModel { kRelative, kAbsolute };
std::string noise_name(NoiseModel noise);  // "relative", "absolute"

struct EstimatedConstant {
  std::string name;
  double initial = 0;           // the start of the search (inside the bounds)
  double lower = 0, upper = 0;  // bounds, finite, lower < upper
  std::string field;            // JSON path for messages, e.g. "estimate.k0"
};

// The culture's age profile at an experiment's first row.
struct ProfileSpec {
  // A formula or table in a; a formula may use the model's constants and the
  // profile-only names (estimated or fixed).
  std::optional<FunctionSpec> function;
  // Otherwise the equilibrium profile y0 x*(a) of the model (y(t_0) = y0):
  // y0 is a number, or the name of an estimated or fixed profile constant.
  double equilibrium_level = 1.0;
  std::string equilibrium_name;  // non-empty: y0 is this name's value
  bool make_compatible = false;  // project a function onto A3 (model/initial_profile.h)
  std::string field = "initial_profile";
};

struct Experiment {
  ReactorLog log;
  ProfileSpec initial_profile;
};

// A robust loss for outlying samples (Ceres: HuberLoss, CauchyLoss, SoftLOneLoss):
// rho(s) applied to each squared residual s = r_i^2, with scale `scale` in
// units of r (ln y for relative noise).
struct RobustLoss {
  std::string type = "none";  // "none", "huber", "cauchy", "soft_l1"
  double scale = 0.03;
};

struct FitOptions {
  int starts = 4;            // searches: the initial values, then starts - 1 seeded points
  std::uint64_t seed = 1;    // of those points (uniform in the bounds)
  bool profiles = true;      // profile likelihood of each estimate (profile_interval_95)
  int max_iterations = 100;  // per search (Levenberg-Marquardt steps of Ceres)
  RobustLoss loss;
  // Use at most this many measured rows, evenly spread over each log (0: all).
  int samples = 0;
  CharacteristicsOptions plant;  // the exact plant that computes <p, u[t]>
};

struct FitSpec {
  ModelSpec model;
  Constants profile_constants;  // fixed values of names used only by initial profiles
  std::vector<Experiment> experiments;
  std::vector<EstimatedConstant> estimate;
  NoiseModel noise = NoiseModel::kRelative;
  FitOptions options;
};

// Throws InputError for a spec that cannot be fitted: no estimate, a name
// estimated twice, a name used nowhere (no formula of the model, no initial
// profile), a constant the model calibrates, bounds that are not finite with
// lower < upper, an initial value outside its bounds, a profile constant that
// is also a model constant or estimated, a bad log (check_reactor_log against
// the model's dilution_bounds), bad options.
void validate_fit_spec(const FitSpec& spec);
// The checks of the estimates and profile constants alone (not the logs, not the options).
void validate_estimates(const FitSpec& spec);

}  // namespace yieldtrack
