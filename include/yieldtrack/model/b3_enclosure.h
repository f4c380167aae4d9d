// A rigorous enclosure of the weighted B3 integral (the certificate's sigma):
//   I(sigma, lambda) = int_0^A e^{sigma a} |k~(a) - lambda T(a)/m| da,
//   k~ = k exp(-D* a - int_0^a mu),  T(a) = int_a^A k~,  m = int_0^A a k~,
// for the computed D* (a point), or over a box of plants (below). A Riemann enclosure on cells x_0
// < ... < x_N (the equilibrium's panel edges, each cut into equal cells): with the interval
// enclosures of k and mu on each cell (AgeFunction::enclose, outward-rounded interval arithmetic),
//   int_0^{x_i} mu  in  M_i = sum_{j<i} h_j mu_j,   on cell i  M_i + [0, h_i] mu_i,
//   k~ on cell i    in  K_i = k_i exp(-(D* [x_i, x_{i+1}] + M_i + [0, h_i] mu_i)),
//   T on cell i     in  sum_{j>i} h_j K_j + [0, h_i] K_i,   m in sum h_j [x_j, x_{j+1}] K_j,
//   I               in  sum_i h_i e^{sigma [x_i, x_{i+1}]} |K_i - lambda T_i / m|.
// The cells are doubled until the enclosure's width is at most `width`, or
// `max_cells` is reached, or the width (which falls like 1/N: first order)
// shows that twice max_cells would not reach it.
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <yieldtrack/expr/interval.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

struct B3EnclosureOptions {
  double width = 1e-3;      // stop when the enclosure is this narrow
  int max_cells = 1 << 15;  // ... or has this many cells
};

struct B3Enclosure {
  bool proven = false;  // false: some function has no bounded enclosure on a cell
  Interval integral;    // contains I(sigma, lambda) when proven
  int cells = 0;
  // The largest distance from `value` (a quadrature's I) to the enclosure's
  // ends: |I - value| <= error_bound (infinite when not proven).
  double error_bound(double value) const;
};

B3Enclosure enclose_b3_integral(const Equilibrium& equilibrium, double sigma, double lambda,
                                const B3EnclosureOptions& options = {});

// The same enclosure for every plant of a box: the formulas of mu and k
// enclosed with the constants in `box` as intervals (constants not in it keep
// their values; a table or callable keeps its own enclosure) and D* anywhere
// in `dilution` (an enclosure of the box's D*, model/equilibrium_enclosure.h),
// on the cells of `equilibrium` (a plant of the box: its panel edges). When
// proven, `integral` contains I(sigma, lambda) of every plant of the box.
// With an empty box and the point D* it is the enclosure above.
B3Enclosure enclose_b3_integral(const Equilibrium& equilibrium, const ConstantIntervals& box,
                                const Interval& dilution, double sigma, double lambda,
                                const B3EnclosureOptions& options = {});

}  // namespace yieldtrack
