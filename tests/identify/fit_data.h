// Reactor logs made by the independent solver (tests/identify/renewal_solver.h)
// for the fit tests: a pump log, measurements with lognormal noise, the
// age-dependent model mu = m0 + m1 a, k = k0 a (2 - a), p = 1 on A = 2.
#pragma once

#include <cmath>
#include <random>

#include "tests/identify/identify_models.h"
#include "tests/identify/renewal_solver.h"
#include <yieldtrack/identify/fit_spec.h>

namespace yieldtrack::testing {

// D held at 0.8 and 1.4 in turn for 2 time units, rows every `step` on [0, horizon].
inline ReactorLog pump_log(double horizon = 10, double step = 0.2) {
  ReactorLog log;
  log.source = "run";
  const int rows = static_cast<int>(std::lround(horizon / step));
  for (int i = 0; i <= rows; ++i) {
    log.t.push_back(i * step);
    log.dilution.push_back(static_cast<int>(std::floor(i * step / 2 + 1e-9)) % 2 ? 1.4 : 0.8);
    log.y.push_back(NAN);
  }
  return log;
}

// y_i = exp(-int D) u_i exp(sigma eps_i) at the rows from `first` on, where
// u_i = free_output[i * steps_per_row] is <p, u[t_i]>.
inline void add_measurements(ReactorLog& log, const std::vector<double>& free_output,
                             int steps_per_row, double sigma, std::uint64_t seed,
                             std::size_t first = 1) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  const std::vector<double> theta = cumulative_dilution(log);
  for (std::size_t i = first; i < log.size(); ++i)
    log.y[i] =
        std::exp(-theta[i]) * free_output[i * steps_per_row] * std::exp(sigma * normal(random));
}

inline ModelSpec age_dependent_model() {
  ModelSpec m;
  m.age_max = 2;
  m.mortality = formula_spec("m0 + m1*a", "model.mortality");
  m.birth_kernel = formula_spec("k0*a*(2-a)", "model.birth_kernel");
  m.output_weight = formula_spec("1", "model.output_weight");
  m.constants = {{"m0", 0.1}, {"m1", 0.5}, {"k0", 3.0}};
  m.dilution_min = 0.2;
  m.dilution_max = 2.5;
  return m;
}

inline RenewalModel age_dependent_renewal(double k0, double m0, double m1, double c) {
  RenewalModel r;
  r.age_max = 2;
  r.mortality_integral = [m0, m1](double a) { return m0 * a + 0.5 * m1 * a * a; };
  r.kernel = [k0](double a) { return k0 * a * (2 - a); };
  r.output_weight = [](double) { return 1.0; };
  r.initial_profile = [c](double a) { return c * std::exp(-3 * a); };
  return r;
}

// k0, m1 and c of the age-dependent model from one log, x0 = c exp(-3 a).
inline FitSpec age_dependent_fit(const ReactorLog& log) {
  FitSpec spec;
  spec.model = age_dependent_model();
  Experiment e;
  e.log = log;
  e.initial_profile.function = formula_spec("c*exp(-3*a)", "initial_profile");
  spec.experiments.push_back(e);
  spec.estimate = {estimated("k0", 5, 2, 20), estimated("m1", 0.3, 0, 1.5),
                   estimated("c", 2, 0.1, 10)};
  spec.options.starts = 1;
  spec.options.profiles = false;
  // 32 steps across [0, 2]: the plant's error (order 8) stays far below the 1 %
  // noise, at half the cost of the default 64.
  spec.options.plant.steps_per_unit_age = 16;
  return spec;
}

// A log of the age-dependent model's truth (k0 = 3, m1 = 0.5, c = 1) with 1 % noise.
inline ReactorLog age_dependent_log(std::uint64_t seed) {
  static const std::vector<double> u =
      renewal_free_output(age_dependent_renewal(3.0, 0.1, 0.5, 1.0), 10, 50);  // h = 0.04
  ReactorLog log = pump_log();
  add_measurements(log, u, 5, 0.01, seed);
  return log;
}

}  // namespace yieldtrack::testing
