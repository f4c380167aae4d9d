// The figures of `verify-tracking --plots DIR`: from one verification result,
//   tracking.svg   y/y_ref, D with D_min, D_max, D_FF, |ln(y/y_ref)| (with the
//                  bound of Theorem 1 (thm:Linf) when a certificate is given;
//                  with the runs over an uncertainty box, the band of y over
//                  their plants beside y and y_ref);
//   reference.svg  y_ref and D_ref = D* - y_ref'/y_ref in [D_min, D_max];
//   residual.svg   the Galerkin residual r(t), when the Galerkin plant ran.
//
// Thread safety: the builders are pure functions returning Figure values; safe to call from any
// thread (writing: report/plot.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/robust_verification.h>
#include <yieldtrack/tracker/scenario.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::report {

// The sharp-rate line of the error panel: r on the window of the observed
// decay fit; empty when no decay was fitted (noise floor) or r is unknown.
std::optional<SharpRateLine> sharp_rate_line(const VerificationResult& result);

// Writes the figures into `dir` (created if missing) and returns the files
// written. `certificate` may be null (the bound is then omitted, and the
// legend says so); `robust`, the runs over the scenario's box, may be null.
std::vector<std::filesystem::path> write_verification_figures(
    const VerificationResult& result, const Scenario& scenario, const Certificate* certificate,
    const std::filesystem::path& dir, const RobustVerification* robust = nullptr);

// The band of y over the plants of `robust` (for TrackingFigureOptions::y_band).
OutputBand output_band(const RobustVerification& robust);

}  // namespace yieldtrack::report
