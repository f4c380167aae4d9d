// The paper's trial system for the certificate tests and benchmark:
// A = 2, mu = 0.1, k = k0 a (2 - a), p = 1, D in [0.5, 1.5], k0 calibrated for D* = 1.
#pragma once

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack::testing_paper {

inline ModelSpec paper_spec() {
  ModelSpec spec;
  spec.age_max = 2;
  spec.mortality.formula = "0.1";
  spec.birth_kernel.formula = "k0*a*(2-a)";
  spec.output_weight.formula = "1.0";  // (not "1": GCC 12 -Wrestrict false positive at -O3)
  spec.constants = {{"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  spec.calibrate = Calibration{"k0", 1.0};
  return spec;
}

inline const Equilibrium& paper_equilibrium() {
  static const Equilibrium eq = Equilibrium::compute(build_model(paper_spec()));
  return eq;
}

}  // namespace yieldtrack::testing_paper
