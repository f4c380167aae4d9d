// The ages that carry a model: with the survival S0(a) = exp(-int_0^a mu) and
// f(a) = max(|k(a)|, |p(a)|), an age c < A ends the effective support when
//   (i)  mu >= 0 on [c, A]   (S0 is non-increasing there), and
//   (ii) S0(c) sup_{[c, A]} f <= 1e-300 max_{[0, c]} S0 f.
// For D >= 0 every integrand of the equilibrium (LotkaSharpe) and of the
// spectrum, k S0 e^{-D a}, p S0 e^{-D a}, is then below 1e-300 times its
// maximum on all of [c, A]: those ages carry nothing a double can hold, and
// the model is computed on [0, c] (build_model). A model whose survival never
// gets that small (int_0^A mu < 690) keeps its written A.
//
// c is the age where int_0^c mu reaches a target (bisection on an adaptive
// Gauss-Kronrod integral of mu between its breakpoints), the target raised
// until (i) and (ii) hold. They are proven when mu, k and p have enclosures:
// (i) by bound_minimum, the left side of (ii) by a lower Riemann sum of mu's
// enclosures on [0, c] and the upper ends of the enclosures of k and p on
// cells of [c, A]; max_{[0, c]} S0 f from values (a value is at most the
// maximum). Without enclosures (a callable) the same inequalities are checked
// on values at 1025 ages of [c, A] and `proven` is false.
//
// Thread safety: a pure function of its arguments; safe from any thread.
#pragma once

#include <string>

#include <yieldtrack/model/age_function.h>

namespace yieldtrack {

struct EffectiveSupport {
  double written_age_max = 0;   // A as written
  double age_max = 0;           // c (= A when nothing underflows)
  bool truncated = false;       // c < A
  bool proven = false;          // (i) and (ii) proven by enclosures (false: checked on values)
  double log_ratio = 0;         // ln of the left side of (ii) over max S0 f, when truncated
  std::string summary() const;  // "effective age_max 23.1 of A = 3000 (proven: ...)"
};

// The effective support of mu, k, p on [0, A], computed only when D_min >= 0
// (otherwise e^{-D a} may grow and nothing is truncated).
EffectiveSupport effective_support(const AgeFunction& mortality, const AgeFunction& birth_kernel,
                                   const AgeFunction& output_weight, double age_max,
                                   double dilution_min);

}  // namespace yieldtrack
