// The figures users read a design from, built from plain typed data:
//
//  tracking_figure:  (a) y and y_ref against t; (b) D with D_min, D_max and the
//                    feedforward D_FF = -y_ref'/y_ref (D_FF); (c) |ln(y/y_ref)| on a
//                    log axis with the certified bound of Theorem 1 (thm:Linf),
//                    kappa(z0) e^{-L t/4}, drawn over it.
//  reference_figure: y_ref with the capacity band [y_min, y_max], and
//                    D_ref = D* - y_ref'/y_ref inside [D_min + margin, D_max - margin]
//                    (the validity class (ValidYref) shrunk by the planning margin).
//  residual_figure:  the Galerkin residual r(t) = ||R[t]||_2 (section 6) on a log axis.
//
// kappa of (thm:Linf) is usually astronomically large (docs/certificate.md, the e^{V0}
// factor). When kappa e^{-L t/4} stays far above the data over the horizon the
// panel draws the decay rate L/4 as a line through the initial error instead,
// and says so in the legend: the slope is certified, the offset is not.
//
// Thread safety: the builders are pure functions returning Figure values; safe to call from any
// thread (writing: report/plot.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/report/plot.h>

namespace yieldtrack {
struct ClosedLoopResult;
struct Certificate;
}  // namespace yieldtrack

namespace yieldtrack::report {

// One closed-loop run on one plant.
struct TrackingRun {
  std::string plant;  // "characteristics", "galerkin", ...
  std::vector<double> t, y, y_ref, dilution;
  std::vector<double> feedforward;  // D_FF(t); may be empty
  std::vector<double> log_error;    // ln(y/y_ref)
};

struct DilutionLimits {
  double min = 0.0, max = 0.0;
};

// What the certificate says about the decay of the state (thm:Linf).
struct DecayBound {
  double rate = 0.0;         // L(y_ref)
  double decay_rate = 0.0;   // L/4
  double log10_kappa = 0.0;  // log10 kappa(z0)
  double deviation = 0.0;    // z0, where kappa was evaluated
  std::string binding;       // "observer" | "internal" | "reference"
};

Figure tracking_figure(const std::vector<TrackingRun>& runs, const DilutionLimits& limits,
                       const std::optional<DecayBound>& bound);

struct ReferencePlot {
  std::vector<double> t, y_ref;
  std::vector<double> log_derivative;  // v'(t) = y_ref'/y_ref
  double equilibrium_dilution = 0.0;   // D*
  DilutionLimits limits;
  double margin = 0.0;
  std::optional<double> y_min, y_max;  // capacity bounds, if the plan had them
};

Figure reference_figure(const ReferencePlot& reference);

struct ResidualRun {
  std::string plant = "galerkin";
  std::vector<double> t, residual;  // r(t), absolute L2 norm
  std::vector<double> relative;     // r(t)/||x~[t]||_2; may be empty
};

Figure residual_figure(const ResidualRun& residual);

// Adapters from the tracker's structs.
TrackingRun tracking_run(const ClosedLoopResult& result);
DecayBound decay_bound(const Certificate& certificate);

}  // namespace yieldtrack::report
