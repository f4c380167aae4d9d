// fit (identify/fit.h): the searches, the uncertainty, the profiles and what
// the data can tell.
#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <cstdint>

#include "identify/fit_residuals.h"
#include "identify/fit_samples.h"
#include "identify/identifiability.h"
#include "identify/least_squares.h"
#include "identify/profile_likelihood.h"
#include <yieldtrack/identify/fit.h>
#include <yieldtrack/identify/sensitivity.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {
namespace {

using namespace identify_detail;

constexpr int kCurvePoints = 241;  // the fitted curve and its band, per experiment

// Seeded points uniform in the bounds; SplitMix64, the same on every platform.
class StartPoints {
 public:
  explicit StartPoints(std::uint64_t seed) : state_(seed) {}
  Eigen::VectorXd next(const std::vector<EstimatedConstant>& estimate) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(estimate.size()));
    for (std::size_t j = 0; j < estimate.size(); ++j)
      x[j] = estimate[j].lower + uniform() * (estimate[j].upper - estimate[j].lower);
    return x;
  }

 private:
  double uniform() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  std::uint64_t state_;
};

Eigen::VectorXd initial_values(const FitSpec& spec) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(spec.estimate.size()));
  for (std::size_t j = 0; j < spec.estimate.size(); ++j) x[j] = spec.estimate[j].initial;
  return x;
}

LeastSquaresProblem problem_for(const FitSpec& spec, int residuals, ResidualFunction f) {
  LeastSquaresProblem p;
  p.residuals = std::move(f);
  p.residual_count = residuals;
  for (const EstimatedConstant& e : spec.estimate) {
    p.lower.push_back(e.lower);
    p.upper.push_back(e.upper);
    p.scale.push_back(parameter_scale(e));
  }
  p.loss = spec.options.loss;
  p.max_iterations = spec.options.max_iterations;
  return p;
}

std::string values_text(const FitSpec& spec, const Eigen::VectorXd& x) {
  std::string text;
  for (std::size_t j = 0; j < spec.estimate.size(); ++j)
    text += (j ? ", " : "") + spec.estimate[j].name + " = " + significant(x[j], 4);
  return text;
}

SearchStart search_from(const LeastSquaresProblem& problem, const Eigen::VectorXd& start, int dof) {
  const std::vector<bool> all(start.size(), true);
  const LeastSquaresResult r = minimise(problem, start, all);
  SearchStart s;
  s.initial = start;
  s.estimate = r.theta;
  s.cost = r.cost;
  s.residual_sd = std::sqrt(r.sum_of_squares / dof);
  s.iterations = r.iterations;
  s.converged = r.converged;
  s.usable = r.usable;
  s.termination = r.termination;
  return s;
}

// The search from each start: the initial values first, then seeded points.
std::vector<SearchStart> run_searches(const LeastSquaresProblem& problem, const FitSpec& spec,
                                      int dof) {
  StartPoints points(spec.options.seed);
  std::vector<SearchStart> starts;
  for (int k = 0; k < spec.options.starts; ++k)
    starts.push_back(
        search_from(problem, k == 0 ? initial_values(spec) : points.next(spec.estimate), dof));
  return starts;
}

// The start with the smallest cost; among starts that end at the same minimum
// (sum of squares within 1e-4 s^2 of it) the first, so that the initial
// values win a tie.
int best_of(const std::vector<SearchStart>& starts, int dof) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(starts.size()); ++k)
    if (starts[k].usable && (best < 0 || starts[k].cost < starts[best].cost)) best = k;
  if (best < 0) return best;
  const double variance = 2 * starts[best].cost / dof;
  for (int k = 0; k < best; ++k)
    if (starts[k].usable && 2 * (starts[k].cost - starts[best].cost) <= 1e-4 * variance) return k;
  return best;
}

void start_warnings(FitResult& r, const FitSpec& spec, double variance) {
  const SearchStart& best = r.starts[r.best_start];
  std::vector<std::string> others;
  for (int k = 0; k < static_cast<int>(r.starts.size()); ++k) {
    const SearchStart& s = r.starts[k];
    if (k == r.best_start || !s.usable || !s.converged) continue;
    if (2 * (s.cost - best.cost) / variance > 1e-2)
      others.push_back("start " + std::to_string(k + 1) + " (" + values_text(spec, s.initial) +
                       ") ended at " + values_text(spec, s.estimate) + " with residual sd " +
                       significant(s.residual_sd, 3));
  }
  if (r.best_start != 0)
    r.warnings.push_back("the search from the initial values ended " +
                         (r.starts[0].usable ? "at a higher sum of squares (residual sd " +
                                                   significant(r.starts[0].residual_sd, 3) + ")"
                                             : std::string("where the model cannot be evaluated")) +
                         ": the estimates come from start " + std::to_string(r.best_start + 1) +
                         " (" + values_text(spec, best.initial) + ")");
  for (const std::string& o : others) r.warnings.push_back("local minimum: " + o);
}

// One experiment's rows of a prediction or sensitivities, by index.
Eigen::VectorXd rows_of(const Eigen::VectorXd& v, const std::vector<std::size_t>& rows) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) out[k] = v[rows[k]];
  return out;
}
Eigen::MatrixXd rows_of(const Eigen::MatrixXd& m, const std::vector<std::size_t>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(k) = m.row(rows[k]);
  return out;
}

// The accurate (Richardson) evaluation at the estimates on every log row and
// the curve grid: the covariance, the fitted values, the band, D*'s gradient.
struct Report {
  std::vector<std::vector<double>> curve_tau;
  Sensitivities at;
};

Report accurate_report(const FitSpec& spec, const FitSamples& samples,
                       const Eigen::VectorXd& theta) {
  Report report;
  std::vector<std::vector<double>> times;
  for (std::size_t e = 0; e < spec.experiments.size(); ++e) {
    const ReactorLog& log = spec.experiments[e].log;
    std::vector<double> tau;
    for (double t : log.t) tau.push_back(t - log.t.front());
    std::vector<double> curve;
    for (int k = 0; k < kCurvePoints; ++k)
      curve.push_back(samples.horizon[e] * k / (kCurvePoints - 1));
    tau.insert(tau.end(), curve.begin(), curve.end());
    times.push_back(tau);
    report.curve_tau.push_back(curve);
  }
  const FreeOutputModel model(spec, times, samples.horizon);
  report.at = log_output_sensitivities(model, theta, DifferenceScheme::kRichardson);
  return report;
}

// The samples' rows of the report, as the search's prediction and sensitivities.
void sample_rows(const Report& report, const FitSamples& samples,
                 FreeOutputModel::Prediction& prediction, std::vector<Eigen::MatrixXd>& jacobian) {
  prediction.dilution = report.at.value.dilution;
  for (std::size_t e = 0; e < samples.rows.size(); ++e) {
    prediction.log_output.push_back(rows_of(report.at.value.log_output[e], samples.rows[e]));
    jacobian.push_back(rows_of(report.at.jacobian[e], samples.rows[e]));
  }
}

// Whether the quantity with gradient `direction` (in theta) moves along a
// direction the data do not see. A gradient below `negligible` (in scaled
// variables) is zero: the quantity does not depend on the estimates at all.
bool in_null_space(const JacobianCovariance& c, const std::vector<double>& scale,
                   const Eigen::RowVectorXd& direction, double negligible = 0) {
  double norm = 0;
  for (Eigen::Index j = 0; j < direction.size(); ++j) norm += std::pow(direction[j] * scale[j], 2);
  if (std::sqrt(norm) <= negligible) return false;
  for (Eigen::Index k = 0; k < c.null_space.cols(); ++k) {
    double dot = 0;
    for (Eigen::Index j = 0; j < direction.size(); ++j)
      dot += direction[j] * scale[j] * c.null_space(j, k);
    if (std::abs(dot) > 1e-6 * std::sqrt(norm)) return true;
  }
  return false;
}

void fill_covariance(FitResult& r, const JacobianCovariance& c, const std::vector<double>& scale,
                     double variance, const Eigen::RowVectorXd& dilution_gradient) {
  const int p = static_cast<int>(r.parameters.size());
  const Eigen::MatrixXd full = variance * c.matrix;
  r.covariance = full;
  r.covariance_rank = c.rank;
  for (int j = 0; j < p; ++j) {
    Eigen::RowVectorXd unit = Eigen::RowVectorXd::Zero(p);
    unit[j] = 1;
    if (!c.computed || in_null_space(c, scale, unit)) {
      r.covariance.row(j).setConstant(NAN);
      r.covariance.col(j).setConstant(NAN);
    }
  }
  r.correlation = Eigen::MatrixXd(p, p);
  for (int j = 0; j < p; ++j)
    for (int k = 0; k < p; ++k)
      r.correlation(j, k) = r.covariance(j, k) / std::sqrt(r.covariance(j, j) * r.covariance(k, k));
  // D* held by a calibration: its differences are rounding (below 1e-9 D*).
  const bool dilution_known =
      c.computed && !in_null_space(c, scale, dilution_gradient,
                                   1e-9 * std::max(1.0, std::abs(r.equilibrium_dilution)));
  r.equilibrium_dilution_se =
      dilution_known
          ? std::sqrt(std::max(0.0, (dilution_gradient * full * dilution_gradient.transpose())(0)))
          : NAN;
}

void fill_estimates(FitResult& r, const FitSpec& spec, const FreeOutputModel& model,
                    const Eigen::VectorXd& theta) {
  r.estimates.clear();
  for (int j = 0; j < static_cast<int>(spec.estimate.size()); ++j) {
    const EstimatedConstant& e = spec.estimate[j];
    ParameterEstimate p;
    p.name = e.name;
    p.value = theta[j];
    p.standard_error = std::sqrt(r.covariance(j, j));
    p.interval_low = p.value - r.t_quantile * p.standard_error;
    p.interval_high = p.value + r.t_quantile * p.standard_error;
    p.at_bound = theta[j] <= e.lower || theta[j] >= e.upper;
    p.model_constant = model.is_model_constant(j);
    p.profile.push_back({theta[j], 0.0});
    r.estimates.push_back(p);
  }
}

void fill_experiments(FitResult& r, const FitSpec& spec, const FitSamples& samples,
                      const Report& report, const Eigen::MatrixXd& covariance) {
  r.experiments.clear();
  const bool relative = spec.noise == NoiseModel::kRelative;
  for (std::size_t e = 0; e < spec.experiments.size(); ++e) {
    const ReactorLog& log = spec.experiments[e].log;
    const Eigen::VectorXd& g = report.at.value.log_output[e];
    const Eigen::MatrixXd& jac = report.at.jacobian[e];
    const std::vector<double> integral = cumulative_dilution(log);
    ExperimentFit x;
    x.source = log.source;
    x.t = log.t;
    x.dilution = log.dilution;
    x.y = log.y;
    x.used.assign(log.size(), false);
    for (std::size_t i : samples.rows[e]) x.used[i] = true;
    for (std::size_t i = 0; i < log.size(); ++i) {
      const double fitted = std::exp(g[i] - integral[i]);
      x.fitted.push_back(fitted);
      x.residuals.push_back(std::isnan(log.y[i]) ? NAN
                            : relative           ? std::log(log.y[i] / fitted)
                                                 : log.y[i] - fitted);
    }
    for (std::size_t k = 0; k < report.curve_tau[e].size(); ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(log.size() + k);
      const double tau = report.curve_tau[e][k];
      const double y = std::exp(g[i] - integrated_dilution(log, tau));
      const double sd =
          std::sqrt(std::max(0.0, (jac.row(i) * covariance * jac.row(i).transpose())(0)));
      const double half = r.t_quantile * sd;
      x.curve_t.push_back(log.t.front() + tau);
      x.curve_y.push_back(y);
      x.curve_low.push_back(relative ? y * std::exp(-half) : y * (1 - half));
      x.curve_high.push_back(relative ? y * std::exp(half) : y * (1 + half));
    }
    r.experiments.push_back(x);
  }
}

// Profiles; returns a point with a clearly smaller sum of squares, if one was met.
std::optional<Eigen::VectorXd> fill_profiles(FitResult& r, const FitSpec& spec,
                                             const LeastSquaresProblem& problem,
                                             const Eigen::VectorXd& theta, double minimum,
                                             double variance) {
  std::optional<Eigen::VectorXd> lower;
  double lowest = -1e-2;
  for (int j = 0; j < static_cast<int>(spec.estimate.size()); ++j) {
    ParameterEstimate& p = r.estimates[j];
    const ProfileRequest request{
        j, theta, minimum, variance, r.t_quantile * r.t_quantile, p.standard_error};
    for (double direction : {-1.0, 1.0}) {
      const ProfileSide side = profile_side(problem, request, direction);
      (direction < 0 ? p.profile_low : p.profile_high) = side.end;
      p.profile.insert(p.profile.end(), side.points.begin(), side.points.end());
      if (side.lowest_delta < lowest) {
        lowest = side.lowest_delta;
        lower = side.lowest_theta;
      }
      if (!side.end) {
        const EstimatedConstant& e = spec.estimate[j];
        const double bound = direction < 0 ? e.lower : e.upper;
        r.warnings.push_back(
            e.name + ": " +
            (side.stopped_unusable
                 ? "the model cannot be evaluated beyond " +
                       significant(side.points.empty() ? theta[j] : side.points.back().value, 4) +
                       " before the profile likelihood reaches the threshold"
                 : "the profile likelihood stays below the threshold up to the " +
                       std::string(direction < 0 ? "lower" : "upper") + " bound " +
                       significant(bound, 4)) +
            ": not identifiable from these data (profile_interval_95 has no " +
            (direction < 0 ? "lower" : "upper") + " end)");
      }
    }
    std::sort(p.profile.begin(), p.profile.end(),
              [](const ProfilePoint& a, const ProfilePoint& b) { return a.value < b.value; });
    p.profiled = true;
  }
  return lower;
}

void bound_and_rank_warnings(FitResult& r, const FitSpec& spec, const JacobianCovariance& c) {
  for (const ParameterEstimate& p : r.estimates) {
    if (!p.at_bound) continue;
    const auto& e = *std::find_if(spec.estimate.begin(), spec.estimate.end(),
                                  [&](const EstimatedConstant& x) { return x.name == p.name; });
    r.warnings.push_back(p.name + " = " + significant(p.value, 6) + " is at its " +
                         (p.value <= e.lower ? "lower" : "upper") +
                         " bound: the data would move it further; its interval_95 is not a 95 % "
                         "interval");
  }
  if (c.rank < static_cast<int>(r.parameters.size())) {
    std::string directions;
    for (Eigen::Index k = 0; k < c.null_space.cols(); ++k) {
      std::vector<std::string> names;
      for (std::size_t j = 0; j < r.parameters.size(); ++j)
        if (std::abs(c.null_space(j, k)) > 1e-3) names.push_back(r.parameters[j]);
      std::string combination = names.size() == 1 ? names[0] : "a combination of ";
      for (std::size_t i = 0; names.size() > 1 && i < names.size(); ++i)
        combination += (i ? ", " : "") + names[i];
      directions += (directions.empty() ? "" : "; ") + combination;
    }
    r.warnings.push_back("the sensitivities have rank " + std::to_string(c.rank) + " of " +
                         std::to_string(r.parameters.size()) + ": the data do not determine " +
                         directions + " (the standard errors involved are null)");
  }
}

void a3_warnings(FitResult& r, const FitSpec& spec, const FreeOutputModel& model,
                 const Equilibrium& eq, const Eigen::VectorXd& theta) {
  for (int e = 0; e < model.experiments(); ++e) {
    const A3Check a3 = check_a3(eq, model.initial_profile(eq, theta, e));
    if (!a3.ok)
      r.warnings.push_back("the initial profile of " + spec.experiments[e].log.source +
                           " at the estimates breaks A3 (the exact plant integrates it as given; "
                           "\"make_compatible\": true projects it): " +
                           a3.message);
  }
}

struct FitRun {
  const FitSpec& spec;
  FitSamples samples;
  int n = 0, p = 0;
};

// Everything after the search, at the estimates theta.
std::optional<Eigen::VectorXd> report_at(FitResult& r, const FitRun& run,
                                         const FreeOutputModel& model,
                                         const LeastSquaresProblem& search,
                                         const Eigen::VectorXd& theta) {
  const FitSpec& spec = run.spec;
  const Report report = accurate_report(spec, run.samples, theta);
  FreeOutputModel::Prediction prediction;
  std::vector<Eigen::MatrixXd> sensitivities;
  sample_rows(report, run.samples, prediction, sensitivities);
  FitResiduals shape(model, run.samples, spec.noise, DifferenceScheme::kRichardson);
  const Eigen::VectorXd residuals = shape.residuals_of(prediction);
  const Eigen::MatrixXd jacobian = shape.jacobian_of(prediction, sensitivities);
  LeastSquaresProblem fixed = search;  // the covariance reads r and J at theta
  fixed.residuals = [&](const Eigen::VectorXd&, Eigen::VectorXd& rr, Eigen::MatrixXd* jj,
                        const std::vector<bool>&) {
    rr = residuals;
    if (jj) *jj = jacobian;
    return true;
  };
  const double minimum = residuals.squaredNorm(), variance = minimum / (run.n - run.p);
  r.residual_sd = std::sqrt(variance);
  r.equilibrium_dilution = report.at.value.dilution;
  const JacobianCovariance c = jacobian_covariance(fixed, theta);
  fill_covariance(r, c, search.scale, variance, report.at.dilution_gradient);
  fill_estimates(r, spec, model, theta);
  Eigen::MatrixXd usable = variance * c.matrix;
  if (!c.computed) usable.setZero();
  fill_experiments(r, spec, run.samples, report, usable);
  r.warnings.clear();
  start_warnings(r, spec, variance);
  if (!r.converged)
    r.warnings.push_back("the search did not converge (" + r.starts[r.best_start].termination +
                         "): raise \"max_iterations\" or start nearer the minimum");
  bound_and_rank_warnings(r, spec, c);
  std::optional<Eigen::VectorXd> lower;
  if (spec.options.profiles) lower = fill_profiles(r, spec, search, theta, minimum, variance);
  for (const std::string& w : correlation_warnings(r, report.at.dilution_gradient, search.scale))
    r.warnings.push_back(w);
  const std::shared_ptr<const Equilibrium> eq = model.equilibrium(theta);
  a3_warnings(r, spec, model, *eq, theta);
  r.notes = structure_notes(model, theta, spec.noise, age_independent_mortality(model, theta), *eq);
  r.fitted_model = eq->model();
  r.fitted_constants = eq->model().constants;
  r.profile_constants = model.profile_constants(theta);
  return lower;
}

}  // namespace

FitResult fit(const FitSpec& spec) {
  validate_fit_spec(spec);
  FitRun run{spec, select_samples(spec)};
  run.n = run.samples.count;
  run.p = static_cast<int>(spec.estimate.size());
  if (run.n <= run.p)
    throw InputError(
        "data", std::to_string(run.n) + " measured rows",
        "the fit needs more measured rows than estimated names (" + std::to_string(run.p) + ")");
  const FreeOutputModel model(spec, run.samples.tau, run.samples.horizon);
  const Eigen::VectorXd initial = initial_values(spec);
  model.evaluate(initial);  // an error at the initial values is the user's to see
  FitResiduals residuals(model, run.samples, spec.noise, DifferenceScheme::kCentral);
  const LeastSquaresProblem search =
      problem_for(spec, run.n,
                  [&residuals](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* j,
                               const std::vector<bool>& free) { return residuals(x, r, j, free); });
  FitResult result;
  for (const EstimatedConstant& e : spec.estimate) result.parameters.push_back(e.name);
  result.samples = run.n;
  result.noise = spec.noise;
  result.t_quantile =
      boost::math::quantile(boost::math::students_t(static_cast<double>(run.n - run.p)), 0.975);
  result.starts = run_searches(search, spec, run.n - run.p);
  for (int round = 0;; ++round) {  // again from a lower point that a profile met
    result.best_start = best_of(result.starts, run.n - run.p);
    if (result.best_start < 0)
      throw NumericalError("no search reached a point where the model can be evaluated (" +
                           residuals.last_error() +
                           "); change the initial values or narrow the bounds");
    const SearchStart& best = result.starts[result.best_start];
    result.converged = best.converged;
    result.iterations = best.iterations;
    const std::optional<Eigen::VectorXd> lower =
        report_at(result, run, model, search, best.estimate);
    if (!lower) break;
    if (round == 2) {
      result.warnings.push_back("a profile found a smaller sum of squares again at " +
                                values_text(spec, *lower) +
                                ": the estimates may be a local minimum");
      break;
    }
    result.starts.push_back(search_from(search, *lower, run.n - run.p));
  }
  return result;
}

}  // namespace yieldtrack
