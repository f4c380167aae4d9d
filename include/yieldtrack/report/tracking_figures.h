// The figures users read a design from, built from plain typed data:
//
//  tracking_figure:  (a) y and y_ref against t (with the capacity bounds
//                    y_min, y_max when given); (b) the applied D with the
//                    reference's dilution D_ref = D* - y_ref'/y_ref (ValidYref) and
//                    D_min, D_max; (c) the observed |ln(y/y_ref)| on a log axis,
//                    with the sharp asymptotic rate r (tracker/asymptotic_rate.h)
//                    as the smallest C e^{-r t} above the observed error on the
//                    decay-fit window (dashed), and the certified bound of Theorem 1
//                    (thm:Linf), kappa(z0) e^{-L t/4}, itself (dotted) when it
//                    comes within the panel, otherwise a legend note giving kappa
//                    and L/4 (kappa is usually astronomically large,
//                    docs/certificate.md); (d) with a price or a demand, the
//                    harvest rate D y achieved and planned (D_ref y_ref) with the
//                    demand d(t); (e) with a price, w(t).
//                    Every run given is drawn (--compare: both plants). With
//                    a band of y over an uncertainty box's plants, (a) draws
//                    its y_min(t) and y_max(t) as two thin lines under y
//                    ("y over the box (N plants)").
//  reference_figure: y_ref with the capacity band [y_min, y_max], and
//                    D_ref = D* - y_ref'/y_ref inside [D_min + margin, D_max - margin]
//                    (the validity class (ValidYref) shrunk by the planning margin).
//  residual_figure:  the Galerkin residual r(t) = ||R[t]||_2 (section 6) on a log axis.
// Axis labels carry the model's units (model/units.h): "t [h]", "D [1/h]".
// Numbers in legends have 4 significant digits.
//
// Thread safety: the builders are pure functions returning Figure values; safe to call from any
// thread (writing: report/plot.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/units.h>
#include <yieldtrack/report/plot.h>
#include <yieldtrack/tracker/production.h>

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

// The sharp asymptotic rate r and the window [from, to] of the observed decay
// fit where the error decays at it (metrics.decay_fit).
struct SharpRateLine {
  double rate = 0.0;
  double from = 0.0, to = 0.0;
  std::string limited_by;  // "population" | "controller"
};

// min and max of y(t) over the N plants of an uncertainty box that were run
// (tracker/robust_verification.h), at the times t.
struct OutputBand {
  std::vector<double> t, y_min, y_max;
  int plants = 0;
};

struct TrackingFigureOptions {
  DilutionLimits limits;
  std::optional<double> equilibrium_dilution;  // D* of the planning model: D_ref = D* + D_FF
  std::optional<DecayBound> bound;             // the certificate's, when it is valid
  std::optional<SharpRateLine> sharp_rate;     // when an observed decay was fitted
  ProductionOptions production;                // price w, demand d, capacity [y_min, y_max]
  std::optional<OutputBand> y_band;            // y over the plants of a box
  ModelUnits units;
};

Figure tracking_figure(const std::vector<TrackingRun>& runs, const TrackingFigureOptions& options);
Figure tracking_figure(const std::vector<TrackingRun>& runs, const DilutionLimits& limits,
                       const std::optional<DecayBound>& bound);

struct ReferencePlot {
  std::vector<double> t, y_ref;
  std::vector<double> log_derivative;  // v'(t) = y_ref'/y_ref
  double equilibrium_dilution = 0.0;   // D*
  DilutionLimits limits;
  double margin = 0.0;
  std::optional<double> y_min, y_max;  // capacity bounds, if the plan had them
  ModelUnits units;
};

Figure reference_figure(const ReferencePlot& reference);

struct ResidualRun {
  std::string plant = "galerkin";
  std::vector<double> t, residual;  // r(t), absolute L2 norm
  std::vector<double> relative;     // r(t)/||x~[t]||_2; may be empty
  ModelUnits units;
};

Figure residual_figure(const ResidualRun& residual);

// Adapters from the tracker's structs.
TrackingRun tracking_run(const ClosedLoopResult& result);
DecayBound decay_bound(const Certificate& certificate);

}  // namespace yieldtrack::report
