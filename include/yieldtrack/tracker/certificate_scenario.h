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
// Thread safety: the functions keep no state and are safe to call from any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/lyapunov_check.h>
#include <yieldtrack/tracker/scenario.h>

namespace yieldtrack {

struct ScenarioCertificateOptions {
  CertificateOptions certificate;
  bool check_simulation = false;
  LyapunovCheckOptions lyapunov;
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

ScenarioCertificate certify_scenario(const Scenario& scenario,
                                     const ScenarioCertificateOptions& options = {});

}  // namespace yieldtrack
