// The certificate of Theorem 1 for a tracking scenario (tracker/scenario.h).
//
// Theorem 1 is about the true system, so the certificate uses the simulated
// (plant) model's D*, k~ and sigma_max, with the controller's saturation
// bounds [D_min, D_max] from the planning model, and the reference's
// sup/inf of y'/y (B2 checked against the plant's D*).
// With `check_simulation`, the closed loop is run on the exact
// (characteristics) plant from the scenario's x0 and V is checked along it
// (tracker/lyapunov_check.h), whatever plant the scenario simulates.
//
// What the certificate covers: Theorem 1 is for the continuous-time
// controller and a reference proven to be in Y for all t >= 0. A scenario with
// a sample period > 0 (zero-order hold) is not covered: the summary line says
// so instead of a bare VALID, and certificate_contradiction() flags a run that
// a VALID certificate says should converge but does not.
// Thread safety: the functions keep no state and are safe to call from any thread.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/standing_assumptions.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/lyapunov_check.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

struct ScenarioCertificateOptions {
  CertificateOptions certificate;
  bool check_simulation = false;
  LyapunovCheckOptions lyapunov;
  // The sharp rate when already computed for this scenario's plant model and
  // controller (VerificationResult::asymptotic_rate): its spectrum is not searched again.
  std::optional<AsymptoticRate> known_asymptotic_rate;
  // The equilibrium of scenario.simulated_model() when already computed
  // (PrecomputedPlant::simulated); null: computed.
  std::shared_ptr<const Equilibrium> known_plant_equilibrium;
  // A1, A2, B1 and A3 already checked for that plant, the bounds and x0
  // (PrecomputedPlant::assumptions); null: checked.
  std::shared_ptr<const StandingAssumptions> known_assumptions;
  // The B3 margins of that plant's equilibrium remembered across certificates
  // (tracker/b3_margin.h; used when it is the memo of the plant certified); null: computed.
  std::shared_ptr<const B3MarginMemo> known_b3_margins;
};

struct ScenarioCertificate {
  Certificate certificate;
  ValidityReport validity;                // of the reference, for the plant's D*
  std::optional<LyapunovCheck> lyapunov;  // with check_simulation and a valid certificate
  std::vector<std::string> warnings;
};

// The certificate's model data for a scenario: the plant's equilibrium with
// the planning model's dilution bounds (B1 re-checked for them).
CertificateModel scenario_certificate_model(const Scenario& scenario, const Equilibrium& plant);

// `known_validity`, when given, is reused if it was computed for the plant's
// D* and the scenario's bounds (its limits match); otherwise it is recomputed.
ScenarioCertificate certify_scenario(const Scenario& scenario,
                                     const ScenarioCertificateOptions& options = {},
                                     const ValidityReport* known_validity = nullptr);

// Non-empty when the certificate is VALID but the run does not converge:
// max |ln(y/y_ref)| over the last quarter of the horizon exceeds 1e-3 and is
// not 10 % below its maximum over the quarter before. Says whether sampled data
// (not covered) explains it or the run contradicts the theorem.
std::string certificate_contradiction(const Certificate& certificate, const Scenario& scenario,
                                      const ClosedLoopResult& run);

}  // namespace yieldtrack
