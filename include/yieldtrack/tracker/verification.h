// verify_tracking: the whole check of one scenario.
//   1. the standing assumptions (tracker/scenario_assumptions.h): A1 of the
//      simulated model, A2 of the bounds, B1 of the plant's D*, A3 for the
//      initial profile on the simulated model (InputError naming the field
//      when one fails; the projection hint for A3);
//   2. the validity class Y (B2) for the planning model's D* and bounds
//      (InputError unless allow_invalid_reference, then a warning);
//   3. the plant (characteristics, galerkin or upwind) and the closed loop;
//   4. the metrics and the sharp asymptotic rate (tracker/asymptotic_rate.h); for galerkin the
//   residual series and the spectrum of
//      M^{-1}N; with `compare`, the characteristics and galerkin plants both
//      run and the largest difference in y is reported;
//   5. what the plant produced (tracker/production.h). An open-loop schedule
//      "reference" is resolved with the planning model's D* first.
//
// Thread safety: verify_tracking keeps no state; one Scenario may be verified on many threads at
// once.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/model/standing_assumptions.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

// What a scenario's plant costs, computed once and shared read-only by many
// verifications whose scenarios differ only in the controller or the
// reference (h(t) does not depend on them, tracker/plant.h).
struct PrecomputedPlant {
  std::shared_ptr<const Equilibrium> planning;   // of scenario.model
  std::shared_ptr<const Equilibrium> simulated;  // of scenario.simulated_model()
  AgeFunction initial_profile;                   // x0, resolved on `simulated`
  std::shared_ptr<const FactoredPlant> plant;    // scenario.plant.plant; null for upwind
  // Of `simulated`: its rightmost roots (rightmost_roots), which give the sharp
  // rate's |Re s1|; a Galerkin plant searches the whole box for its modes.
  std::shared_ptr<const Spectrum> spectrum;
  // A1, A2, B1 of `simulated` with the planning model's bounds and A3 of x0
  // (tracker/scenario_assumptions.h), required to hold by precompute_plant.
  std::shared_ptr<const StandingAssumptions> assumptions;
};

// The shared part of a scenario (whose plant is characteristics or galerkin
// for a factored plant; upwind keeps only the equilibria and x0).
PrecomputedPlant precompute_plant(const Scenario& scenario);

struct VerificationOptions {
  bool compare = false;
  // Built by precompute_plant for a scenario with the same models, x0,
  // plant settings and horizon (the caller guarantees it); null: computed.
  std::shared_ptr<const PrecomputedPlant> precomputed = nullptr;
  // scenario_validity() of a scenario with the same reference, planning model
  // and validity options (the caller guarantees it); null: checked.
  std::shared_ptr<const ValidityReport> validity = nullptr;
};

// B2 for the scenario's reference: the validity class Y (ValidYref) on the
// planning model's D* and dilution bounds, with the scenario's validity options.
ValidityReport scenario_validity(const Scenario& scenario, double planning_dilution);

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
  std::vector<ClosedLoopResult> compared_runs;  // with compare: both plants' runs, exact first
  ProductionReport production;                  // of `run`, against the noise-free output
  AsymptoticRate asymptotic_rate;  // of the simulated model, beside metrics.decay_rate (observed)
};

// The initial profile of a scenario on the simulated model's equilibrium.
AgeFunction resolve_initial_profile(const InitialProfileSpec& spec, const Equilibrium& plant);

// InputError for a scenario with an uncertainty box (verify_over_box runs its
// plants, tracker/robust_verification.h).
VerificationResult verify_tracking(const Scenario& scenario,
                                   const VerificationOptions& options = {});

}  // namespace yieldtrack
