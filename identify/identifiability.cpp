// What the data can tell (identify/identifiability.h).
#include "identify/identifiability.h"

#include <algorithm>
#include <cmath>

#include <yieldtrack/identify/sensitivity.h>
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/model/units.h>

namespace yieldtrack::identify_detail {
namespace {

constexpr int kAges = 33;

std::vector<double> sample(const AgeFunction& f, double age_max) {
  std::vector<double> values(kAges);
  for (int i = 0; i < kAges; ++i) values[i] = f(age_max * i / (kAges - 1));
  return values;
}

bool unchanged(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, change = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max({scale, std::abs(a[i]), std::abs(b[i])});
    change = std::max(change, std::abs(a[i] - b[i]));
  }
  return change <= 1e-12 * std::max(scale, 1e-300);
}

// (b - a) / h when it is the same at every age (within 1e-6), else NaN.
double constant_difference(const std::vector<double>& a, const std::vector<double>& b, double h) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = (b[i] - a[i]) / h;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi - lo <= 1e-6 * std::max(std::abs(hi), std::abs(lo)) ? 0.5 * (lo + hi) : NAN;
}

std::string transient_note(const FreeOutputModel& model, const Equilibrium& fitted) {
  const Spectrum spectrum = rightmost_roots(fitted);
  double re = -INFINITY;
  for (const auto& s : spectrum.roots)
    if (s.real() < -1e-9) re = std::max(re, s.real());
  if (!std::isfinite(re)) return "";
  const double settle = 3 / std::abs(re);
  int late = 0, total = 0;
  for (int e = 0; e < model.experiments(); ++e)
    for (double tau : model.times(e)) {
      ++total;
      late += tau > settle;
    }
  const std::string unit = fitted.model().units.time, rate = rate_unit(fitted.model().units);
  return "the information on the population is in the transient, which decays like e^{Re s1 t} "
         "with Re s1 = " +
         significant(re, 4) + (rate.empty() ? "" : " " + rate) + ": " + std::to_string(late) +
         " of " + std::to_string(total) +
         " samples lie later than t - t0 = 3/|Re s1| = " + significant(settle, 4) +
         (unit.empty() ? "" : " " + unit) + ", where they mostly measure D*";
}

}  // namespace

std::vector<double> age_independent_mortality(const FreeOutputModel& model,
                                              const Eigen::VectorXd& theta) {
  std::vector<double> shift(model.parameters(), 0.0);
  const AgeModel base = model.equilibrium(theta)->model();
  const double age_max = base.age_max;
  const auto mu = sample(base.mortality, age_max), k = sample(base.birth_kernel, age_max),
             p = sample(base.output_weight, age_max);
  for (int j = 0; j < model.parameters(); ++j) {
    if (!model.is_model_constant(j)) continue;
    const EstimatedConstant& e = model.spec().estimate[j];
    const double h = 1e-3 * parameter_scale(e);
    Eigen::VectorXd x = theta;
    x[j] += (x[j] + h <= e.upper) ? h : -h;
    const double step = x[j] - theta[j];
    try {
      const AgeModel moved = model.equilibrium(x)->model();
      if (!unchanged(k, sample(moved.birth_kernel, age_max)) ||
          !unchanged(p, sample(moved.output_weight, age_max)))
        continue;
      const double d = constant_difference(mu, sample(moved.mortality, age_max), step);
      if (std::isfinite(d) && d != 0) shift[j] = d;
    } catch (const std::exception&) {
      continue;  // the neighbouring model does not build: no statement
    }
  }
  return shift;
}

std::vector<std::string> structure_notes(const FreeOutputModel& model, const Eigen::VectorXd& theta,
                                         NoiseModel noise, const std::vector<double>& shift,
                                         const Equilibrium& fitted) {
  std::vector<std::string> notes;
  for (int j = 0; j < model.parameters(); ++j) {
    if (shift[j] == 0) continue;
    const std::string& name = model.spec().estimate[j].name;
    notes.push_back(name + " is an age-independent part of the mortality (d mu/d " + name + " = " +
                    significant(shift[j], 4) +
                    " at every age): it acts exactly like the dilution, so the data identify it "
                    "only through D* (dD*/d" +
                    name + " = " + significant(-shift[j], 4) +
                    "); it is told apart from the other constants only by what they do to the "
                    "transient");
  }
  (void)theta;
  if (noise == NoiseModel::kRelative)
    notes.push_back(
        "relative noise: ln y + int D = ln <p, u[t]> does not depend on the dilution record, so "
        "the "
        "dilution applied carries no information about the population; what informs is the "
        "transient (the sampling times and the initial profile)");
  else
    notes.push_back(
        "absolute noise: y = exp(-int D) <p, u[t]>, so the dilution record only weights the "
        "samples; the information about the population is in the transient");
  bool all_equilibrium = true;
  for (const Experiment& e : model.spec().experiments)
    all_equilibrium = all_equilibrium && !e.initial_profile.function;
  if (all_equilibrium) {
    notes.push_back(
        "every log starts from the equilibrium profile y0 x*: then y = y0 exp(int (D* - D)) "
        "exactly, so the data measure D* and y0 and nothing else (there is no transient)");
    return notes;
  }
  const std::string transient = transient_note(model, fitted);
  if (!transient.empty()) notes.push_back(transient);
  return notes;
}

std::vector<std::string> correlation_warnings(const FitResult& r,
                                              const Eigen::RowVectorXd& gradient,
                                              const std::vector<double>& scale) {
  std::vector<std::string> warnings;
  const int p = static_cast<int>(r.parameters.size());
  for (int j = 0; j < p; ++j)
    for (int k = j + 1; k < p; ++k) {
      const double rho = r.correlation(j, k);
      if (!(std::abs(rho) > 0.99)) continue;
      // The 2 x 2 block in scaled variables: the ridge (largest variance) and
      // the determined direction (smallest).
      Eigen::Matrix2d c;
      c << r.covariance(j, j) / (scale[j] * scale[j]), r.covariance(j, k) / (scale[j] * scale[k]),
          r.covariance(j, k) / (scale[j] * scale[k]), r.covariance(k, k) / (scale[k] * scale[k]);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c);
      const Eigen::Vector2d ridge = eig.eigenvectors().col(1), fixed = eig.eigenvectors().col(0);
      const Eigen::Vector2d g(gradient[j] * scale[j], gradient[k] * scale[k]);
      const double along = g.norm() > 0 ? std::abs(g.dot(ridge)) / g.norm() : 1.0;
      // Enough digits to show how close to 1: 0.9993, 0.999957.
      const int digits = std::max(
          4, static_cast<int>(std::ceil(-std::log10(std::max(1 - std::abs(rho), 1e-12)))) + 2);
      std::string text = r.parameters[j] + " and " + r.parameters[k] + " are " +
                         significant(std::abs(rho), std::min(digits, 10)) +
                         " correlated: the data fix their combination ";
      if (along < 0.2) {
        text += "through D* (D* = " + significant(r.equilibrium_dilution, 5) + " +- " +
                significant(r.equilibrium_dilution_se, 2) + "), not each";
      } else {
        // fixed = (a, b) in scaled variables: a theta_j / s_j + b theta_k / s_k.
        const double a = fixed[0] / scale[j], b = fixed[1] / scale[k];
        text += r.parameters[j] + (b / a >= 0 ? " + " : " - ") + significant(std::abs(b / a), 3) +
                " " + r.parameters[k] + ", not each";
      }
      warnings.push_back(text);
    }
  return warnings;
}

}  // namespace yieldtrack::identify_detail
