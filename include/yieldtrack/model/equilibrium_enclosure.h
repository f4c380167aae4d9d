// The range of D* over an uncertainty box Theta, proven:
//   F(D, theta) = int_0^A k(a; theta) exp(-D a - M(a; theta)) da,
//   M(a; theta) = int_0^a mu(.; theta),   D*(theta): F(D*, theta) = 1   (LotkaSharpe)
// F is strictly decreasing in D, so an interval enclosure F(D, B) of F over a
// sub-box B of Theta that lies entirely below 1 proves D > D*(theta) for every
// theta in B, entirely above 1 proves D < D*(theta). F(D, B) is a sum over age
// cells [a, b] (uniform cells split at the model's breakpoints): for smooth
// formulas of mu and k, the Taylor form at the cell's middle m,
//   int_a^b f = (b - a) f(m) + f'(m) ((b-m)^2 - (m-a)^2)/2 + f''(xi) ((b-m)^3 + (m-a)^3)/6,
// with f = k e^{-g}, g = D a + M, f' = (k' - k g') e^{-g},
// f'' = (k'' - 2 k' g' - k mu' + k g'^2) e^{-g}, and M(m) from the same form
// on the half cells; otherwise (tables, abs/min/max/?: nodes) the Riemann
// enclosure (b - a) k([a, b]) exp(-D [a, b] - M([a, b])). Every value is the
// interval evaluation of the formula trees with the constants as intervals
// (expr/expression.h, outward rounding), so the bounds are proven.
//
// On a sub-box B with centre c the enclosure is also taken in the mean-value
// form F(D, c) + sum_i dF/dtheta_i(D, B) (B_i - c_i), with
// dF/dtheta_i = int (dk/dtheta_i - k dM/dtheta_i) e^{-g} enclosed on the
// cells (the formulas' symbolic derivatives in the constants), and the two
// enclosures intersected: its excess shrinks like the square of B's width.
//
// Each end is found by branch and bound: the sub-box whose bound is the
// widest is split (along the constant with the largest share of the
// mean-value form's width) until the bound is within tolerance / 2 of the largest (smallest)
// D* computed at the box's vertices and the sub-boxes' centres. D* need not
// be monotone in a constant, so corner values alone prove nothing.
//
// Every plant must satisfy A1 (mu, k, p >= 0 on [0, A], proven over the box
// on the age cells) and B1 (D* in (D_min, D_max)); a plant found to break
// one is an InputError naming the constant(s) at the offending end.
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <optional>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/uncertainty.h>

namespace yieldtrack {

struct EquilibriumEnclosureOptions {
  double tolerance = 1e-3;           // hi - lo at most the sampled range + tolerance
  int age_cells = 64;                // uniform age cells (before the breakpoints)
  int max_boxes = 2000;              // sub-boxes per end at most
  double dilution_tolerance = 1e-5;  // width of the bisection in D
};

struct EquilibriumEnclosure {
  double lo = 0, hi = 0;  // proven: D*(theta) in [lo, hi] for every theta in the box
  double sampled_lo = 0, sampled_hi = 0;  // least and largest D* at the sampled plants
  Constants argmin, argmax;               // the plants where they were found
  int boxes = 0;                          // sub-boxes evaluated (both ends)
  bool taylor = true;                     // second-order Taylor cells (false: Riemann cells)
  int age_cells = 0;                      // uniform age cells used (age_cells doubled until the
                                          // nominal D* is enclosed within tolerance / 4)
  // hi - lo - (sampled_hi - sampled_lo) <= tolerance (false: max_boxes ran out first;
  // the bounds are still proven, only wider).
  bool within_tolerance = true;
};

// InputError (see above) for a box with a plant that breaks A1 or B1,
// validate(uncertainty, model) first; NumericalError when a function has no
// enclosure (a callable without one) or when max_boxes runs out before B1
// is proven for every plant.
EquilibriumEnclosure enclose_equilibrium(const AgeModel& model, const Uncertainty& uncertainty,
                                         const EquilibriumEnclosureOptions& options = {});

// A proven enclosure of D* over a sub-box without branch and bound: the
// bisection in D on the whole of `box` (its intervals need not contain the
// model's values; it is not validated), started from D* at its centre, on
// `age_cells` uniform age cells (EquilibriumEnclosure::age_cells of the whole
// box). Wider than the true range by the enclosure's excess, which falls like
// the square of the box's width. nullopt when the bounds are not proven
// inside (D_min, D_max); InputError when the centre plant breaks B1.
std::optional<Interval> enclose_equilibrium_on(const AgeModel& model, const Uncertainty& box,
                                               int age_cells);

}  // namespace yieldtrack
