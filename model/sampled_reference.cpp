#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/sampled_reference.h>

namespace yieldtrack {
namespace {

// The end T of the sampled interval [0, T] (see the header).
double sampled_end(const SampledReferenceOptions& o) {
  const double t =
      o.tail.kind == ReferenceTail::Kind::kUnbounded ? std::max(o.tail.time, o.end) : o.tail.time;
  if (!(t > 0) || !std::isfinite(t)) {
    throw InputError(o.field + ".tail_time", format_number(o.tail.time),
                     "a sampled reference needs [0, T] with T > 0: a period, a switch time, or "
                     "(unbounded) a tail_time or horizon");
  }
  return t;
}

// f on [0, T] extended beyond T as the tail says; `rate` marks a derivative.
AgeFunction extended(AgeFunction f, const ReferenceTail& tail, double end, bool rate) {
  if (tail.kind == ReferenceTail::Kind::kPeriodic) return periodic_extension(f, end);
  const std::string description = f.description();
  const bool zero_after = rate && tail.kind == ReferenceTail::Kind::kConstantAfter;
  return AgeFunction::callable(
      [f, end, zero_after](double t) { return zero_after && t > end ? 0.0 : f(t); }, description);
}

void require_positive(const AgeFunction& y, double end, const std::string& field) {
  for (int i = 0; i <= 1000; ++i) {
    const double t = end * i / 1000;
    if (!(y(t) > 0)) {
      throw InputError(field + ".y", format_number(y(t)),
                       "must be > 0 (a yield reference), at t = " + format_number(t));
    }
  }
}

}  // namespace

AgeFunction periodic_extension(const AgeFunction& f, double period) {
  return AgeFunction::callable(
      [f, period](double t) { return f(t - period * std::floor(t / period)); }, f.description());
}

ReferencePtr sampled_reference(const VectorisedSampler& value, const VectorisedSampler& derivative,
                               const SampledReferenceOptions& options) {
  const double end = sampled_end(options);
  AgeFunction y, dy;
  if (derivative) {
    y = chebyshev_function(value, 0, end, options.description, options.field + ".y");
    dy = chebyshev_function(derivative, 0, end, "d/dt " + options.description,
                            options.field + ".derivative");
  } else {
    ChebyshevPair pair =
        chebyshev_function_and_derivative(value, 0, end, options.description, options.field + ".y");
    y = pair.value;
    dy = pair.derivative;
  }
  require_positive(y, end, options.field);
  return std::make_shared<FormulaReference>(extended(y, options.tail, end, false),
                                            extended(dy, options.tail, end, true), options.tail,
                                            y.breakpoints());
}

}  // namespace yieldtrack
