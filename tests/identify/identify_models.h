// Specs shared by the identification tests.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "tests/model/paper_model.h"
#include <yieldtrack/identify/fit_spec.h>

namespace yieldtrack::testing {

inline EstimatedConstant estimated(const std::string& name, double initial, double lower,
                                   double upper) {
  return EstimatedConstant{name, initial, lower, upper, "estimate." + name};
}

// A log of `times` with dilution `dilution` (held) and yields `y` (NaN: not measured).
inline ReactorLog log_of(std::vector<double> times, std::vector<double> dilution,
                         std::vector<double> y, const std::string& source = "log") {
  ReactorLog log;
  log.source = source;
  log.t = std::move(times);
  log.dilution = std::move(dilution);
  log.y = std::move(y);
  return log;
}

// The linear-chain model: mu = m, k = b a, p = 1 on a long age axis (A = 24,
// where the population beyond A is below 1e-20), x0 = c e^{-r a}. Then
// M0 = int x, M1 = int a x obey M0' = -m M0 + b M1, M1' = M0 - m M1, so with
// s = sqrt(b):  <p, u[t]> = e^{-m t} (cosh(s t) c / r + s sinh(s t) c / r^2),  D* = s - m.
inline FitSpec linear_chain_spec() {
  FitSpec spec;
  ModelSpec& m = spec.model;
  m.age_max = 24;
  m.mortality = formula_spec("m", "model.mortality");
  m.birth_kernel = formula_spec("b*a", "model.birth_kernel");
  m.output_weight = formula_spec("1", "model.output_weight");
  m.constants = {{"m", 1.0}, {"b", 4.0}};
  m.dilution_min = 0;
  m.dilution_max = 5;
  Experiment e;
  e.log = log_of({0, 4}, {1, 1}, {1, NAN});
  e.initial_profile.function = formula_spec("c*exp(-r*a)", "initial_profile");
  spec.experiments.push_back(e);
  spec.estimate = {estimated("b", 4, 1, 9), estimated("m", 1, 0.2, 3), estimated("c", 1.5, 0.1, 10),
                   estimated("r", 3, 1, 6)};
  spec.options.plant.steps_per_unit_age = 16;
  return spec;
}

struct LinearChain {
  double b, m, c, r;
  double g(double t) const { return -m * t + std::log(c) + std::log(q(t)); }
  double q(double t) const {
    const double s = std::sqrt(b);
    return std::cosh(s * t) / r + s * std::sinh(s * t) / (r * r);
  }
  // d g / d (b, m, c, r)
  std::vector<double> gradient(double t) const {
    const double s = std::sqrt(b), ch = std::cosh(s * t), sh = std::sinh(s * t);
    const double dq_ds = t * sh / r + sh / (r * r) + s * t * ch / (r * r);
    const double dq_dr = -ch / (r * r) - 2 * s * sh / (r * r * r);
    return {dq_ds / (2 * s) / q(t), -t, 1 / c, dq_dr / q(t)};
  }
};

}  // namespace yieldtrack::testing
