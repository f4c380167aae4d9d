// verify_tracking: the whole check of one scenario.
//   1. A3 for the initial profile on the simulated model (InputError with the
//      projection hint when it fails);
//   2. the validity class Y (B2) for the planning model's D* and bounds
//      (InputError unless allow_invalid_reference, then a warning);
//   3. the plant (characteristics, galerkin or upwind) and the closed loop;
//   4. the metrics; for galerkin the residual series and the spectrum of
//      M^{-1}N; with `compare`, the characteristics and galerkin plants both
//      run and the largest difference in y is reported;
//   5. what the plant produced (tracker/production.h). An open-loop schedule
//      "reference" is resolved with the planning model's D* first.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

struct VerificationOptions {
  bool compare = false;
};

struct GalerkinDiagnostics {
  std::vector<double> residual;           // r(t) = exp(-int (D - D*)) r_free(t), at run.t
  std::vector<double> residual_relative;  // r(t) / ||x~[t]||
  std::vector<GalerkinEigenvalue> eigenvalues;
  std::string basis;
  int pairs = 0;
};

struct PlantComparison {
  std::vector<std::string> plants;       // the plants compared, reference first
  double max_relative_difference_y = 0;  // max_t |y_b / y_a - 1|
  double max_abs_difference_y = 0;
  double at_time = 0;
};

struct VerificationResult {
  ClosedLoopResult run;
  TrackingMetrics metrics;
  ValidityReport validity;
  A3Check a3;
  double planning_dilution = 0, plant_dilution = 0;
  double initial_projection = 0;  // Pi(x0) on the simulated model
  std::vector<std::string> warnings;
  std::optional<GalerkinDiagnostics> galerkin;
  std::optional<PlantComparison> comparison;
  ProductionReport production;  // of `run`, against the noise-free output
};

// The initial profile of a scenario on the simulated model's equilibrium.
AgeFunction resolve_initial_profile(const InitialProfileSpec& spec, const Equilibrium& plant);

VerificationResult verify_tracking(const Scenario& scenario,
                                   const VerificationOptions& options = {});

}  // namespace yieldtrack
