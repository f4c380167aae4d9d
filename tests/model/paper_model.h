// The paper's trial system (section 6), shared by the model tests:
// A = 2, mu = 0.1, k = k0 a (2 - a), p = 1, D in [0.5, 1.5], k0 calibrated to D* = 1.
#pragma once

#include <yieldtrack/model/age_model.h>

namespace yieldtrack::testing {

inline FunctionSpec formula_spec(const char* formula, const char* field) {
  return FunctionSpec{std::string(formula), {}, {}, std::string(field)};
}

inline ModelSpec paper_spec(bool calibrate = true) {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = formula_spec("mu", "mortality");
  spec.birth_kernel = formula_spec("k0*a*(2-a)", "birth_kernel");
  spec.output_weight = formula_spec("1 + 0*a", "output_weight");
  spec.constants = {{"mu", 0.1}, {"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  if (calibrate) spec.calibrate = Calibration{"k0", 1.0};
  return spec;
}

}  // namespace yieldtrack::testing
