// The model the concurrency tests share between threads: A = 2,
// mu = 0.1 (1 + 0.2 a), k = 2 a (2 - a), p = 1 + 0.1 a, D in [0.5, 1.5],
// every function a formula.
#pragma once

#include <yieldtrack/model/age_model.h>

namespace yieldtrack::testing {

inline AgeModel formula_model() {
  ModelSpec spec;
  spec.age_max = 2.0;
  spec.mortality = {"mu*(1 + 0.2*a)", {}, {}, "mortality"};
  spec.birth_kernel = {"k0*a*(2-a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1 + 0.1*a", {}, {}, "output_weight"};
  spec.constants = {{"mu", 0.1}, {"k0", 2.0}};
  spec.dilution_min = 0.5;
  spec.dilution_max = 1.5;
  return build_model(spec);
}

}  // namespace yieldtrack::testing
