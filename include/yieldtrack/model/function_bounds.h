// The minimum of a function on [from, to], bracketed:
//   lower <= min f <= value = f(where),
// `lower` proven by branch and bound on enclosures (AgeFunction::enclose,
// interval arithmetic): the interval is cut at the function's breakpoints,
// the cell with the least lower bound is halved until the bracket is within
// the tolerance (or the sign asked for is decided and the cell budget spent),
// and every cell's midpoint and ends are evaluated for `value`. This is how
// A1 (k, p, mu >= 0) and A3 (x0 > 0) are proven, not sampled.
//
// A callable has no enclosure: then `proven` is false, `lower` equals
// `value`, and both come from `samples` equally spaced points and the
// breakpoints (a sampled check: a negative value between samples is not
// seen); the callers say so.
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <limits>

#include <yieldtrack/model/age_function.h>

namespace yieldtrack {

struct MinimumOptions {
  // The bracket is closed when value - lower <= absolute + relative * |value|.
  double relative = 1e-9, absolute = 1e-300;
  int max_cells = 4096;  // enclosures computed at most
  int samples = 2001;    // points of the sampled check (callables)
};

struct MinimumBound {
  double lower = -std::numeric_limits<double>::infinity();  // f >= lower on [from, to]
  double value = std::numeric_limits<double>::infinity();   // the least value found ...
  double where = 0;                                         // ... at this point
  bool proven = false;  // lower is proven (false: sampled, lower = value)
  bool closed = false;  // the bracket met the tolerance
  bool finite = true;   // no value was inf or NaN (else `value` is it, at `where`)
  int cells = 0;        // enclosures computed
  // f >= 0, resp. f > 0, on all of [from, to]: proven, or at least not
  // contradicted by a sample (`proven` tells which).
  bool nonnegative() const { return finite && lower >= 0; }
  bool positive() const { return finite && lower > 0; }
};

// Throws std::invalid_argument unless from <= to (both finite), max_cells >= 1
// and samples >= 1.
MinimumBound bound_minimum(const AgeFunction& f, double from, double to,
                           const MinimumOptions& options = {});

}  // namespace yieldtrack
