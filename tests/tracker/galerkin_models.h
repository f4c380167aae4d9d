// Models and initial profiles for the Galerkin plant tests, with the closed
// forms the independent references need.
//   paper:      A = 2, mu = 0.1,        k = k0 a (2 - a),       p = 1, D* = 1 (k0 calibrated)
//   aged:       A = 2, mu = 0.1 + 2a^2, k = k0 a (2 - a),       p = 1, D* = 1
//   peaked:     A = 2, mu = 0.1 + 2a^2, k = k0 a^4 (2 - a)^4,   p = 1, D* = 1
// Compatible profiles x0 = f + beta g with beta = (<k, f> - f(0)) / (g(0) - <k, g>),
// so that x0(0) = <k, x0> (A3), the integrals by the equilibrium's quadrature.
#pragma once

#include <cmath>
#include <string>

#include "galerkin_renewal.h"
#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack::testing {

struct GalerkinCase {
  AgeModel model;
  Equilibrium equilibrium;
  Spectrum spectrum;
  std::function<double(double)> cumulative_mortality;  // closed form of int_0^a mu
};

inline GalerkinCase galerkin_case(const std::string& mortality, const std::string& kernel,
                                  std::function<double(double)> cumulative_mortality) {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = FunctionSpec{mortality, {}, {}, "mortality"};
  spec.birth_kernel = FunctionSpec{kernel, {}, {}, "birth_kernel"};
  spec.output_weight = FunctionSpec{"1 + 0*a", {}, {}, "output_weight"};
  spec.constants = {{"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  AgeModel model = build_model(spec);
  Equilibrium equilibrium = Equilibrium::compute(model);
  Spectrum spectrum = compute_spectrum(equilibrium);
  return {model, equilibrium, spectrum, std::move(cumulative_mortality)};
}

inline GalerkinCase paper_case() {
  return galerkin_case("0.1 + 0*a", "k0*a*(2-a)", [](double a) { return 0.1 * a; });
}

// The paper's case, computed once per test program.
inline const GalerkinCase& galerkin_paper() {
  static const GalerkinCase c = paper_case();
  return c;
}

constexpr int kGrid = 400;  // reference steps per age A (Richardson with 2 kGrid)
constexpr double kHorizon = 20.0;
inline GalerkinCase aged_case() {
  return galerkin_case("0.1 + 2*a^2", "k0*a*(2-a)",
                       [](double a) { return 0.1 * a + 2.0 * a * a * a / 3.0; });
}
inline GalerkinCase peaked_case() {
  return galerkin_case("0.1 + 2*a^2", "k0*a^4*(2-a)^4",
                       [](double a) { return 0.1 * a + 2.0 * a * a * a / 3.0; });
}

inline AgeFunction compatible_profile(const GalerkinCase& c, const std::string& f,
                                      const std::string& g) {
  const AgeFunction ff = AgeFunction::formula(f, {}, "x0");
  const AgeFunction gg = AgeFunction::formula(g, {}, "x0");
  const QuadratureRule& rule = c.equilibrium.rule();
  double kf = 0, kg = 0;
  for (Eigen::Index i = 0; i < rule.nodes.size(); ++i) {
    const double a = rule.nodes(i), k = c.model.birth_kernel(a);
    kf += rule.weights(i) * k * ff(a);
    kg += rule.weights(i) * k * gg(a);
  }
  const double beta = (kf - ff(0.0)) / (gg(0.0) - kg);
  return AgeFunction::callable([=](double a) { return ff(a) + beta * gg(a); },
                               f + " + " + std::to_string(beta) + " (" + g + ")");
}

inline RenewalProblem renewal_problem(const GalerkinCase& c, const AgeFunction& x0) {
  return RenewalProblem{c.model.age_max,
                        c.equilibrium.dilution(),
                        c.cumulative_mortality,
                        [k = c.model.birth_kernel](double a) { return k(a); },
                        [p = c.model.output_weight](double a) { return p(a); },
                        [x0](double a) { return x0(a); }};
}

// Largest relative difference |h(t_j) - y_j| / |y_j| over t_j = j A / n >= from.
template <class Plant>
double max_relative_error(const Plant& plant, const std::vector<double>& reference, double age_max,
                          int n, double from = 0.0) {
  double worst = 0;
  for (std::size_t j = 0; j < reference.size(); ++j) {
    const double t = j * age_max / n;
    if (t < from - 1e-12) continue;
    worst = std::max(worst, std::abs(plant.free_output(t) - reference[j]) / std::abs(reference[j]));
  }
  return worst;
}

}  // namespace yieldtrack::testing
