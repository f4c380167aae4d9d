// The paper's trial system (section 6) for the tracker tests: A = 2, mu = 0.1,
// k = k0 a (2 - a) with k0 calibrated to D* = 1, p = 1, D in [0.5, 1.5].
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/tracker/controller.h>

namespace yieldtrack::testing {

inline const DilutionBounds kBounds{0.5, 1.5};  // the paper's D in [0.5, 1.5]

inline AgeModel paper_model(double mortality = 0.1, bool calibrate = true) {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = {"mu", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(2-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1", {}, {}, "output_weight"};
  spec.constants = {{"mu", mortality}, {"k0", 2.0004}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  if (calibrate) spec.calibrate = Calibration{"k0", 1.0};
  return build_model(spec);
}

// x0 = x* (1 + c (cos 3a + beta a)), with beta chosen so that x0(0) = <k, x0>
// exactly (A3): the perturbation phi satisfies phi(0) = int k~ phi.
inline AgeFunction perturbed_profile(const Equilibrium& eq, double c = 0.5) {
  double moment = 0;
  for (Eigen::Index i = 0; i < eq.rule().nodes.size(); ++i) {
    moment += eq.rule().weights(i) * eq.kernel_at_nodes()(i) * std::cos(3 * eq.rule().nodes(i));
  }
  double beta = (1.0 - moment) / eq.mean_age();
  auto shared = std::make_shared<Equilibrium>(eq);
  return AgeFunction::callable(
      [shared, c, beta](double a) {
        return shared->profile(a) * (1.0 + c * (std::cos(3 * a) + beta * a));
      },
      "perturbed x*");
}

// Gauss rule on [0, A] split where a -> psi(t - a) loses smoothness (t - a = j A).
inline QuadratureRule age_rule_at(double t, double age_max = 2.0) {
  std::vector<double> breaks;
  for (double b = t; b > 0; b -= age_max) {
    if (b < age_max) breaks.push_back(b);
  }
  std::sort(breaks.begin(), breaks.end());
  return gauss_legendre_rule(0, age_max, 8, 16, breaks);
}

// The paper's model, its equilibrium and the perturbed start-up x0 of section 6.
struct PaperLoop {
  AgeModel model = paper_model();
  Equilibrium eq = Equilibrium::compute(model);
  AgeFunction x0 = perturbed_profile(eq);
};

}  // namespace yieldtrack::testing
