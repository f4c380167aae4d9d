// The observed exponential decay rate r of a series v(t) ~ C e^{-r t} that may
// oscillate (the modes of the error loop M, the spectrum of the population):
// the slope of the envelope of ln|v|, fitted only where |v| stands above the
// numerical noise of the run.
//   floor  = max(noise_floor, noise_factor * noise), where the noise is read off
//            the last tenth of the run: the larger of its largest second
//            difference (rounding noise is rough from sample to sample) and its
//            largest |v| (an adaptive solver's dense output makes its noise
//            smooth between steps; a run that reached its floor ends on it);
//   window = [t_a, t_b]: t_b the last time the envelope max_{s >= t} |v(s)| is
//            above the floor, t_a the start of the last `tail_fraction` of
//            [fit_from, t_b];
//   rate   = minus the length-weighted median of the slopes of the edges of
//            the upper hull of (t, ln|v|) on the window (the long edges join
//            the tops of successive lobes).
// The rate is null when the envelope falls by less than `min_decades` over the
// window or fewer than `min_fit_points` samples lie above the floor: too little
// signal gives no number rather than a wrong one.
//
// Thread safety: a pure function of its arguments; safe to call from any thread.
#pragma once

#include <optional>
#include <vector>

namespace yieldtrack {

struct DecayFitOptions {
  double tail_fraction = 0.7;  // the window: this last part of [fit_from, t_b]
  double noise_floor = 1e-14;  // |v| at or below this is never fitted
  double noise_factor = 10;    // the floor: this times the noise measured on the tail
  double min_decades = 1.0;    // the envelope must fall by this many decades over the window
  int min_fit_points = 10;     // samples above the floor needed for a rate
};

struct DecayFit {
  std::optional<double> rate;  // r; none without enough signal
  int points = 0;              // vertices of the upper hull on the window
  double start = 0, end = 0;   // the window [t_a, t_b]
};

// `t` increasing, `v` of the same size; samples before `fit_from` (the end of
// saturation, say) are never fitted.
DecayFit fit_decay(const std::vector<double>& t, const std::vector<double>& v, double fit_from,
                   const DecayFitOptions& options = {});

}  // namespace yieldtrack
