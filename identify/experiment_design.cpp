// D-optimal sampling times (identify/experiment_design.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "identify/fit_samples.h"
#include <yieldtrack/identify/experiment_design.h>
#include <yieldtrack/identify/free_output_model.h>
#include <yieldtrack/identify/sensitivity.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

void check_design(const DesignSpec& d) {
  if (!(d.duration > 0) || !std::isfinite(d.duration))
    throw InputError("duration", format_number(d.duration), "must be a positive time");
  const int p = static_cast<int>(d.estimate.size());
  if (d.samples < std::max(2, p))
    throw InputError("samples", std::to_string(d.samples),
                     "must be at least 2 and at least the number of estimated names (" +
                         std::to_string(p) + ")");
  if (!(d.noise_level > 0) || !std::isfinite(d.noise_level))
    throw InputError("noise_level", format_number(d.noise_level), "must be a positive number");
  if (!(d.min_spacing >= 0) || d.min_spacing * (d.samples - 1) > d.duration)
    throw InputError("min_spacing", format_number(d.min_spacing),
                     "must be >= 0 and leave room for the samples: (samples - 1) min_spacing <= "
                     "duration");
  if (d.candidates != 0 && d.candidates < d.samples)
    throw InputError("candidates", std::to_string(d.candidates),
                     "must be at least the number of samples (0: the default)");
}

void check_schedule(const ReactorLog& s, const ModelSpec& model) {
  if (s.t.empty()) return;
  if (s.t.front() != 0)
    throw InputError(s.field(0, "t"), format_number(s.t.front()),
                     "a dilution schedule starts at t = 0 (the start of the experiment)");
  ReactorLog checked = s;
  checked.y.assign(s.size(), NAN);
  checked.y[0] = 1;           // the schedule needs no yield
  if (checked.size() == 1) {  // one row: a constant dilution
    checked.t.push_back(1);
    checked.dilution.push_back(s.dilution[0]);
    checked.y.push_back(NAN);
    if (!checked.rows.empty()) checked.rows.push_back(checked.rows.back());
  }
  check_reactor_log(checked, model.dilution_min, model.dilution_max);
}

// D at time t: the schedule's zero-order hold, or the constant.
double dilution_at(const DesignSpec& d, double constant, double t) {
  if (d.schedule.t.empty()) return constant;
  std::size_t j = 0;
  while (j + 1 < d.schedule.size() && d.schedule.t[j + 1] <= t) ++j;
  return d.schedule.dilution[j];
}

double integral_to(const DesignSpec& d, double constant, double t) {
  if (d.schedule.t.empty()) return constant * t;
  return identify_detail::integrated_dilution(d.schedule, t);
}

double log_det(const Eigen::MatrixXd& f) {
  const Eigen::LLT<Eigen::MatrixXd> llt(f);
  if (llt.info() != Eigen::Success) return kMinusInfinity;
  double sum = 0;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double d = llt.matrixL()(i, i);
    if (!(d > 0)) return kMinusInfinity;
    sum += 2 * std::log(d);
  }
  return sum;
}

Eigen::MatrixXd information(const Eigen::MatrixXd& rows, const std::vector<int>& chosen) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(rows.cols(), rows.cols());
  for (int k : chosen) f += rows.row(k).transpose() * rows.row(k);
  return f;
}

class Selection {
 public:
  Selection(const Eigen::MatrixXd& rows, const std::vector<double>& times, double spacing)
      : rows_(rows), times_(times), spacing_(spacing) {}

  // Greedy: each step adds the candidate with the largest log(1 + r F^{-1} r^T).
  void greedy(int samples) {
    const Eigen::Index p = rows_.cols();
    double ridge = 0;
    for (Eigen::Index k = 0; k < rows_.rows(); ++k)
      ridge = std::max(ridge, rows_.row(k).squaredNorm());
    Eigen::MatrixXd f = 1e-12 * std::max(ridge, 1e-300) * Eigen::MatrixXd::Identity(p, p);
    for (int s = 0; s < samples; ++s) {
      const Eigen::LLT<Eigen::MatrixXd> llt(f);
      int best = -1;
      double gain = -1;
      for (int c = 0; c < static_cast<int>(times_.size()); ++c) {
        if (!feasible(c, -1)) continue;
        const double g = rows_.row(c) * llt.solve(rows_.row(c).transpose());
        if (g > gain) gain = g, best = c;
      }
      if (best < 0)
        throw InputError("min_spacing", format_number(spacing_),
                         "leaves no room for " + std::to_string(samples) + " samples");
      chosen_.push_back(best);
      f += rows_.row(best).transpose() * rows_.row(best);
    }
  }

  // Exchanges of one chosen time for a candidate while log det F grows.
  int exchange() {
    int accepted = 0;
    double current = log_det(information(rows_, chosen_));
    for (int sweep = 0; sweep < 50; ++sweep) {
      bool improved = false;
      for (std::size_t i = 0; i < chosen_.size(); ++i) {
        const Eigen::MatrixXd without =
            information(rows_, chosen_) - rows_.row(chosen_[i]).transpose() * rows_.row(chosen_[i]);
        int best = -1;
        double value = current;
        for (int c = 0; c < static_cast<int>(times_.size()); ++c) {
          if (c == chosen_[i] || !feasible(c, static_cast<int>(i))) continue;
          const double v = log_det(without + rows_.row(c).transpose() * rows_.row(c));
          if (v > value + 1e-10 * (1 + std::abs(value))) value = v, best = c;
        }
        if (best >= 0) {
          chosen_[i] = best;
          current = value;
          improved = true;
          ++accepted;
        }
      }
      if (!improved) break;
    }
    return accepted;
  }

  std::vector<int> chosen() const { return chosen_; }

 private:
  // Candidate c keeps the spacing to every chosen time but the one at `skip`.
  bool feasible(int c, int skip) const {
    for (int i = 0; i < static_cast<int>(chosen_.size()); ++i) {
      if (i == skip) continue;
      const double gap = std::abs(times_[c] - times_[chosen_[i]]);
      if (gap == 0 || gap < spacing_ - 1e-12 * (1 + spacing_)) return false;
    }
    return true;
  }

  const Eigen::MatrixXd& rows_;
  const std::vector<double>& times_;
  double spacing_;
  std::vector<int> chosen_;
};

// The candidates: `candidates` equally spaced points on [0, T], or by default
// the multiples of a round step (1, 2, 2.5 or 5 times a power of ten) at most
// T / (40 N), and T.
std::vector<double> candidate_grid(const DesignSpec& d) {
  std::vector<double> t;
  if (d.candidates > 0) {
    for (int k = 0; k < d.candidates; ++k) t.push_back(d.duration * k / (d.candidates - 1));
    return t;
  }
  const double most = d.duration / (40.0 * d.samples);
  const double decade = std::pow(10.0, std::floor(std::log10(most)));
  double step = decade;
  for (double f : {2.0, 2.5, 5.0})
    if (f * decade <= most * (1 + 1e-12)) step = f * decade;
  for (long k = 0; k * step <= d.duration * (1 + 1e-12); ++k) t.push_back(k * step);
  if (t.back() < d.duration * (1 - 1e-12)) t.push_back(d.duration);
  return t;
}

FitSpec as_fit_spec(const DesignSpec& d) {
  FitSpec f;
  f.model = d.model;
  f.profile_constants = d.profile_constants;
  Experiment e;
  e.initial_profile = d.initial_profile;
  f.experiments.push_back(e);
  f.estimate = d.estimate;
  f.noise = d.noise;
  f.options.plant = d.plant;
  return f;
}

Eigen::VectorXd scales_of(const DesignSpec& d) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(d.estimate.size()));
  for (std::size_t j = 0; j < d.estimate.size(); ++j) s[j] = parameter_scale(d.estimate[j]);
  return s;
}

// The plan's rows: t = 0, the sampling times and the schedule's changes.
void make_plan(DesignResult& r, const DesignSpec& d, double constant) {
  std::vector<double> t{0};
  t.insert(t.end(), r.times.begin(), r.times.end());
  for (double s : d.schedule.t)
    if (s <= d.duration) t.push_back(s);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  r.plan = ReactorLog{};
  r.plan.source = "plan";
  for (double x : t) {
    r.plan.t.push_back(x);
    r.plan.dilution.push_back(dilution_at(d, constant, x));
    r.plan.y.push_back(NAN);
    r.measure.push_back(std::binary_search(r.times.begin(), r.times.end(), x));
  }
}

}  // namespace

DesignResult design_experiment(const DesignSpec& d) {
  check_design(d);
  const FitSpec f = as_fit_spec(d);
  validate_estimates(f);
  check_schedule(d.schedule, d.model);
  const double spacing = d.min_spacing > 0 ? d.min_spacing : d.duration / (2.0 * d.samples);
  std::vector<double> times = candidate_grid(d);
  const int m = static_cast<int>(times.size());
  for (int i = 0; i < d.samples; ++i) times.push_back(d.duration * i / (d.samples - 1));
  const FreeOutputModel model(f, {times}, {d.duration});
  DesignResult r;
  const int p = model.parameters();
  r.nominal = Eigen::VectorXd(p);
  for (int j = 0; j < p; ++j) {
    r.parameters.push_back(d.estimate[j].name);
    r.nominal[j] = d.estimate[j].initial;
  }
  const Sensitivities s = log_output_sensitivities(model, r.nominal, DifferenceScheme::kRichardson);
  r.equilibrium_dilution = s.value.dilution;
  const double constant = std::isnan(d.dilution) ? r.equilibrium_dilution : d.dilution;
  if (d.schedule.t.empty() &&
      !(constant >= d.model.dilution_min && constant <= d.model.dilution_max))
    throw InputError("dilution", format_number(constant),
                     "must lie inside the model's dilution_bounds [" +
                         format_number(d.model.dilution_min) + ", " +
                         format_number(d.model.dilution_max) + "]");
  // Rows of the information in scaled variables theta_j / s_j, noise included.
  const Eigen::VectorXd scale = scales_of(d);
  Eigen::MatrixXd rows = s.jacobian[0] * scale.asDiagonal();
  for (Eigen::Index k = 0; k < rows.rows(); ++k) {
    const double yhat = std::exp(s.value.log_output[0][k] - integral_to(d, constant, times[k]));
    rows.row(k) *= (d.noise == NoiseModel::kRelative ? 1.0 : yhat) / d.noise_level;
  }
  const Eigen::MatrixXd candidates = rows.topRows(m), equal = rows.bottomRows(d.samples);
  const std::vector<double> candidate_times(times.begin(), times.begin() + m);
  Selection selection(candidates, candidate_times, spacing);
  selection.greedy(d.samples);
  r.exchanges = selection.exchange();
  std::vector<int> chosen = selection.chosen();
  std::sort(chosen.begin(), chosen.end());
  for (int c : chosen) r.times.push_back(candidate_times[c]);
  r.equal_times.assign(times.end() - d.samples, times.end());
  const Eigen::MatrixXd f_opt = information(candidates, chosen);
  Eigen::MatrixXd f_equal = equal.transpose() * equal;
  const double log_scale = 2 * scale.array().log().sum();  // det in theta's units
  r.log_det = log_det(f_opt) - log_scale;
  r.equal_log_det = log_det(f_equal) - log_scale;
  if (!std::isfinite(r.log_det))
    throw InputError("estimate", "",
                     "the Fisher information is singular: the output y does not "
                     "determine these names at any time in [0, duration]");
  r.covariance = scale.asDiagonal() * f_opt.inverse() * scale.asDiagonal();
  r.standard_errors = r.covariance.diagonal().cwiseSqrt();
  if (std::isfinite(r.equal_log_det)) {
    r.equal_covariance = scale.asDiagonal() * f_equal.inverse() * scale.asDiagonal();
    r.equal_standard_errors = r.equal_covariance.diagonal().cwiseSqrt();
  } else {
    r.equal_covariance = Eigen::MatrixXd::Constant(p, p, NAN);
    r.equal_standard_errors = Eigen::VectorXd::Constant(p, NAN);
  }
  make_plan(r, d, constant);
  return r;
}

}  // namespace yieldtrack
