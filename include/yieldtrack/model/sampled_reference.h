// A formula reference (model/references.h) from functions of t known only by
// their samples (numpy functions, measured profiles): y_ref on [0, T] is
// rebuilt by piecewise Chebyshev interpolation (model/chebyshev_function.h),
// y_ref' from its own sampler or, without one, as the exact derivative of
// y_ref's interpolant. The samplers are called only here, a few times with
// all their abscissae at once. The interval [0, T] follows the tail:
//   periodic        T = the period; y_ref(t) = y_ref(t mod T)
//   constant_after  T = the switch time; y_ref(t) = y_ref(T), y_ref'(t) = 0 for t > T
//   unbounded       T = max(tail time, `end`); both held at their value at T beyond
// The validity class Y (ValidYref) is checked on the result like any formula
// reference; y_ref > 0 on the samples is an InputError here.
//
// Thread safety: the returned reference is immutable and safe to share; the
// samplers are not kept.
#pragma once

#include <string>

#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

struct SampledReferenceOptions {
  ReferenceTail tail;
  double end = 0;     // the horizon to cover for an unbounded tail (e.g. the simulation's)
  std::string field;  // JSON path of the reference, for errors ("reference")
  std::string description = "sampled";
};

// f on [0, period) repeated: f(t - period floor(t / period)) (period > 0); for
// a periodic reference, or a periodic plan's weight and demand.
AgeFunction periodic_extension(const AgeFunction& f, double period);

// `derivative` may be empty (no sampler): y_ref' is then the interpolant's derivative.
ReferencePtr sampled_reference(const VectorisedSampler& value, const VectorisedSampler& derivative,
                               const SampledReferenceOptions& options);

}  // namespace yieldtrack
