// The paper's start-up (1 -> 3 in 5 time units) on its system without
// calibration (k0 = 2.0004, mu = 0.1, D* near 1), and a box around that
// plant: k0 in [1.95, 2.05], mu in [0.08, 0.12].
#pragma once

#include <memory>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/uncertainty.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack::testing {

inline Scenario paper_startup_scenario() {
  Scenario s;
  s.model = paper_model(0.1, false);
  s.reference = std::make_shared<PolynomialTransitionReference>(1.0, 3.0, 5.0);
  return s;
}

inline Uncertainty paper_k0_mu_box() {
  Uncertainty u;
  u.constants = {{"k0", {1.95, 2.05}}, {"mu", {0.08, 0.12}}};
  return u;
}

}  // namespace yieldtrack::testing
