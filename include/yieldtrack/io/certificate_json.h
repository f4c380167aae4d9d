// JSON output of the certificate of Theorem 1, of the Lyapunov check along a
// run, and of a gain tuning (see README.md):
//   {"valid", "reasons", "notes", "rate", "rate_supremum", "state_decay_rate",
//    "terms": {"observer", "internal", "reference"}, "binding",
//    "parameters": {"p1", "p2", "sigma", "lambda", "M", "alpha1", "alpha2"},
//    "constants": {"beta", "beta1", "beta2", "K1", "K2", "K1_tilde", "mu1", "mu2", ...},
//    "overshoot": {"deviation", "log10_kappa"}, "tradeoff": [...], "gains": {...},
//    "asymptotic_rate": {...} or null}
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/lyapunov_check.h>
#include <yieldtrack/tracker/tuning.h>

namespace yieldtrack::io {

Json certificate_to_json(const Certificate& certificate);
// Figures of the check; the series (t, V, bounds, ...) only when `series`.
Json lyapunov_check_to_json(const LyapunovCheck& check, bool series = false);
Json gains_to_json(const ControllerGains& gains);
// {"value", "limited_by", "spectral_gap", "controller_rate", "sample_period", "note"}
Json asymptotic_rate_to_json(const AsymptoticRate& rate);
Json tuning_to_json(const TuningResult& result);

}  // namespace yieldtrack::io
