// Interval enclosures of the log-derivative q = g / y of a reference: y is
// y_ref and g the y_ref' it computes (its derivative tree, or the derivative
// formula given), two functions of t with enclosures (formulas: the trees'
// interval evaluation, <yieldtrack/expr/expression.h>). On a cell X = [a, b]:
//   naive              Q(X) = G(X) / Y(X)
//   mean value form    q(X) in q(m) + Q'(X) (X - m),  m = (a + b) / 2,
//                      Q'(X) = (G'(X) Y(X) - G(X) Y'(X)) / (Y(X) Y(X)),
// G', Y' the derivative trees of g and y, q(m) enclosed from [m, m]. The mean
// value form needs g and y Lipschitz on X, which holds on a cell free of the
// switches of their non-smooth nodes (`smooth`, from switches()); the
// enclosure is the intersection of both forms. Where Y(X) is not proven > 0
// or an enclosure is undefined, nothing is proven on X (nullopt).
//
// Thread safety: immutable after construction; safe to use from any thread.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <yieldtrack/expr/interval.h>
#include <yieldtrack/model/age_function.h>

namespace yieldtrack {

// Where q may fail to be smooth on [from, to]: closed intervals holding every
// switch of a non-smooth node of y or g (merged, ascending), and cut points
// (a callable's breakpoints). `complete` is false when the search ran out of
// budget: then no cell counts as smooth.
struct LogDerivativeSwitches {
  std::vector<std::pair<double, double>> intervals;
  std::vector<double> points;
  bool complete = true;
};

class LogDerivativeEnclosure {
 public:
  // nullopt when y or g has no enclosure (a callable without one).
  static std::optional<LogDerivativeEnclosure> of(const AgeFunction& value,
                                                  const AgeFunction& derivative);

  // An interval holding q(t) for every t in [from, to]; nullopt when nothing
  // is proven there. `smooth`: [from, to] meets no switch (see switches()).
  std::optional<Interval> on(double from, double to, bool smooth) const;
  // q(t) enclosed from the point t; nullopt when undefined there.
  std::optional<Interval> at(double t) const;
  LogDerivativeSwitches switches(double from, double to) const;
  // Whether the mean value form is available (both functions are formulas).
  bool has_mean_value_form() const { return value_slope_.has_value(); }

 private:
  LogDerivativeEnclosure(AgeFunction value, AgeFunction derivative);
  std::optional<Interval> mean_value_form(double from, double to, const Interval& y,
                                          const Interval& g) const;

  AgeFunction value_, derivative_;
  std::optional<AgeFunction> value_slope_, derivative_slope_;  // y', g' (formulas only)
};

}  // namespace yieldtrack
