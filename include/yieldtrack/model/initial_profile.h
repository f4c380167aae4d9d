// Initial age profiles x0(a) and assumption A3:
//   x0 > 0 on [0, A] and x0(0) = <k, x0> (compatibility with (BC)).
// The sign is proven by interval arithmetic (model/function_bounds.h); a
// callable profile is sampled, and the check says it is not proven.
// make_compatible() projects a positive profile onto the compatible set while
// keeping <p, x0> (documented in the README).
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

struct A3Check {
  bool ok = false;      // nothing contradicts A3
  bool proven = false;  // x0 > 0 proven by interval arithmetic (false: sampled, or not positive)
  std::string message;  // where it is negative, <k, x0> vs x0(0), the projection hint
  double minimum = 0;   // min of x0 on [0, A]
  double argmin = 0;    // where
  double boundary_value = 0;  // x0(0)
  double birth_integral = 0;  // <k, x0>
  double output = 0;          // <p, x0>
};

// Relative tolerance for x0(0) = <k, x0>.
A3Check check_a3(const Equilibrium& equilibrium, const AgeFunction& x0, double tolerance = 1e-6);

// A compatible profile with the same <p, x0>; requires x0 > 0 (InputError otherwise).
AgeFunction make_compatible(const Equilibrium& equilibrium, const AgeFunction& x0);

}  // namespace yieldtrack
