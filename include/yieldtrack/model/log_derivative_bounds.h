// sup and inf of v' = y_ref'/y_ref on [from, to], bracketed and proven, by
// interval branch and bound on the enclosures of LogDerivativeEnclosure:
//   sup.lo <= sup_{t in [from, to]} v'(t) <= sup.hi,
//   inf.lo <= inf_{t in [from, to]} v'(t) <= inf.hi.
// [from, to] is cut at the switches of the non-smooth nodes (each switch
// interval its own cell, enclosed without the mean value form); for the sup,
// the cell with the largest upper bound is halved until the bracket is closed
// (sup.hi - sup.lo <= absolute + relative |sup.lo|) or `max_boxes` cells have
// been enclosed; the inf likewise. Upper bounds come from cell enclosures,
// lower bounds from the point enclosures at the cells' middles and ends, so
// both ends of each bracket are proven. A cell where nothing is proven (y not
// proven > 0, an enclosure undefined) has the upper bound +inf: it is halved
// first, and if the budget ends before it is resolved sup.hi = +inf
// (`enclosed` false).
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <limits>

#include <yieldtrack/model/log_derivative_enclosure.h>

namespace yieldtrack {

struct LogDerivativeBoundOptions {
  int max_boxes = 20000;  // cell enclosures at most, for the sup and for the inf each
  double relative = 1e-13, absolute = 1e-15;
};

struct Bracket {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double at = 0;  // a time where v' >= lo (sup) or v' <= hi (inf) is proven
};

struct LogDerivativeBounds {
  Bracket sup, inf;
  bool enclosed = false;  // sup.hi and inf.lo are finite (every cell left is enclosed)
  bool closed = false;    // both brackets met the tolerance
  int boxes = 0;          // cell enclosures computed (sup and inf together)
};

// Throws std::invalid_argument unless from <= to (both finite) and max_boxes >= 1.
LogDerivativeBounds bound_log_derivative(const LogDerivativeEnclosure& q, double from, double to,
                                         const LogDerivativeBoundOptions& options = {});

}  // namespace yieldtrack
