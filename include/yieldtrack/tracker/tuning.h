// Tuning the controller gains (gamma, l1, l2) of (D_FF)-(D_CL) with NLopt.
//
// Objectives:
//   guaranteed  maximise the certified rate L(y_ref) of Theorem 1 (tracker/certificate.h;
//               with the default parameter choice L = fraction * min(beta1, sigma_max, mu1)),
//               or its supremum min(beta1(l), sigma_max, mu1(gamma)) itself;
//   simulated   minimise int_0^T ln(y/y_ref)^2 dt on the exact plant (any callable
//               objective; exact_plant_objective() builds the default one), subject to a
//               valid certificate for the tuned gains.
// The search is over ln(gamma), ln(l1), ln(l2) in the user's box, by NLopt's
// derivative-free LN_SBPLX (Subplex: robust on the non-smooth min of terms).
// Pole placement (tune_by_pole_placement): the closed form of tracker/asymptotic_rate.h,
// gains (r, 2r, 2r^2) with -alpha(M) = r for a requested r below the population's
// spectral gap |Re s1|; no search.
// Note: sigma_max does not depend on the gains and mu1 only through min(2, gamma),
// so once the reference term binds (and gamma >= 2) the guaranteed rate cannot grow.
//
// Thread safety: tune_scenario keeps no state (its NLopt optimiser is local to the call) and is
// safe to call from many threads at once; a GainObjective is called on the calling thread only.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/reference.h>
#include <yieldtrack/tracker/asymptotic_rate.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/closed_loop.h>
#include <yieldtrack/tracker/controller.h>

namespace yieldtrack {

struct Scenario;

struct GainRange {
  double min = 0, max = 0;
};

struct TuningOptions {
  enum class Objective { kGuaranteed, kSimulated };
  Objective objective = Objective::kGuaranteed;
  bool use_supremum = false;  // guaranteed: maximise rate_supremum instead of rate
  GainRange gamma{0.5, 10.0}, l1{0.5, 20.0}, l2{0.5, 50.0};
  int max_evaluations = 200;
  double relative_tolerance = 1e-4;                  // on the gains
  int progress_every = 10;                           // one progress line per this many evaluations
  std::function<void(const std::string&)> progress;  // null: silent
  CertificateOptions certificate;                    // how each candidate is certified
};

// A simulated objective: a cost to minimise for given gains (e.g. the ISE of ln(y/y_ref)).
using GainObjective = std::function<double(const ControllerGains&)>;

struct TuningResult {
  std::string objective;  // "guaranteed_rate", "guaranteed_rate_supremum", "simulated_ise"
  bool maximise = true;
  ControllerGains initial, best;
  double initial_objective = 0, best_objective = 0;
  Certificate initial_certificate, best_certificate;
  int evaluations = 0;
  std::string algorithm = "LN_SBPLX";
  std::string stop_reason;
  // The tuned gains with the scenario's other controller settings (z0, sample
  // period; defaults for tune_gains): the block to paste into a scenario.
  ControllerOptions tuned_controller;
  // Remarks on what the tuning covers (tune_scenario: a scenario's
  // uncertainty box is not used; the gains are tuned for the nominal plant).
  std::vector<std::string> warnings;
};

// The options of an objective named "guaranteed" or "simulated" (InputError
// "tuning.objective" otherwise), with its defaults: 200 evaluations and a progress
// line every 20 (guaranteed), 60 and 5 (simulated: each evaluation is a simulation).
TuningOptions tuning_options(const std::string& objective);

// InputError (fields "tuning.gamma_range", "tuning.l1_range", "tuning.l2_range",
// "tuning.max_evaluations", and validate(CertificateOptions)'s) for empty or
// non-positive ranges, fewer than one evaluation or bad certificate options.
// Initial gains outside the box are clamped into it for the search start.
void validate_tuning(const TuningOptions& options);

// `simulated` is required for Objective::kSimulated.
TuningResult tune_gains(const CertificateModel& model, const CertificateReference& reference,
                        const ControllerGains& initial, const TuningOptions& options,
                        const GainObjective& simulated = nullptr);

// int_0^T ln(y/y_ref)^2 dt of the closed loop on the exact plant built once from
// (equilibrium, x0); the controller's other settings (z0, sample period) from `base`.
GainObjective exact_plant_objective(const Equilibrium& plant_equilibrium, const AgeFunction& x0,
                                    ReferencePtr reference, const ControllerOptions& base,
                                    const DilutionBounds& bounds, const ClosedLoopOptions& loop);

// A scenario's tuning: certificate for the simulated model with the planning
// bounds (tracker/certificate_scenario.h), the ISE on the exact plant from the
// scenario's x0 over its simulation horizon, starting from its gains.
TuningResult tune_scenario(const Scenario& scenario, const TuningOptions& options);

struct PolePlacementResult {
  double requested_rate = 0;
  ControllerGains gains;
  AsymptoticRate asymptotic_rate;     // of the placed gains (with the scenario's sample period)
  Certificate certificate;            // Theorem 1 for the placed gains
  std::vector<std::string> warnings;  // as TuningResult::warnings
};

// The warning of a scenario with an uncertainty box, which tuning does not
// use (empty without a box).
std::vector<std::string> tuning_box_warnings(const Scenario& scenario);

// InputError (field `field`) unless 0 < rate < |Re s1| of the simulated model.
PolePlacementResult tune_by_pole_placement(const Scenario& scenario, double rate,
                                           const std::string& field = "--rate");

}  // namespace yieldtrack
